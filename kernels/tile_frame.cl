/* The tiled kernels: a work-item tests only the spheres of its screen tile's list (host/
 * tiles/tile_binning.cpp), which holds every sphere whose silhouette can touch the tile,
 * front to back. Tiles are tile_width x tile_height pixels, numbered row-major from the
 * bottom left; tile_width is a multiple of RC_LANES, so a work-item's pixels share one
 * tile. In a build with the extended path each tile's list comes in two parts
 * (host/tiles/tile_list_split.h): the spheres in float, then those on the extended path,
 * each walked front to back in a loop of its own.
 *   render_tiles: the whole frame; same launch shape, arguments and output as
 *     render_frame, with the lists in place of the extended spheres' index list.
 * kernels/drag_frame.cl reruns them over the tiles where sphere 1 can be seen. */

/* A tile's list, in the two parts. */
typedef struct {
    __global const uint* offsets;
    __global const rc_tile_entry* entries;
    __global const uint* extended_offsets;
    __global const rc_tile_entry* extended_entries;
} tile_lists;

/* The nearest hit of each of the RC_LANES pixels from (column0, row) of tile `tile`,
 * through the tile's list; 0 where the tile lists nothing (then `ray` and `hit` are
 * unset). */
int tile_nearest_hit(__constant const rc_camera* cam, RC_SPHERE_SPACE const rc_sphere* spheres,
                     __constant const rc_camera_lo* cam_lo,
                     __global const rc_sphere_lo* spheres_lo, const tile_lists* lists, uint width,
                     uint height, uint tile, uint column0, uint row, primary_ray* ray,
                     nearest_hit* hit)
{
    const uint begin = lists->offsets[tile];
    const uint end = lists->offsets[tile + 1];
#if RC_EXTENDED
    const uint extended_begin = lists->extended_offsets[tile];
    const uint extended_end = lists->extended_offsets[tile + 1];
    if (begin == end && extended_begin == extended_end)
        return 0;
#else
    if (begin == end)
        return 0;
#endif

    const vreal column = to_vreal(RC_LANE_INDEX) + (real_t)column0;
    *ray = primary_ray_through(cam, column, row, width, height);

    *hit = nearest_hit_none();
    for (uint k = begin; k < end; ++k) {
        const rc_tile_entry entry = lists->entries[k];
        /* Every lane's hit lies before anything this entry or a later one can show. */
        if (RC_ALL(hit->t < (real_t)entry.nearest_t))
            break;
        intersect_sphere(&spheres[entry.sphere], (RC_MASK)entry.sphere, ray->eye, ray->dir, hit);
    }
#if RC_EXTENDED
    for (uint k = extended_begin; k < extended_end; ++k) {
        const rc_tile_entry entry = lists->extended_entries[k];
        if (RC_ALL(hit->t < (real_t)entry.nearest_t))
            break;
        intersect_flagged_sphere(spheres, spheres_lo, cam, cam_lo, (RC_MASK)entry.sphere, ray,
                                 hit);
    }
#endif
    return 1;
}

/* The RC_LANES pixels from (column0, row) of tile `tile`: shaded, or the background and
 * nothing else where the tile lists nothing (then `hit` is no hit and `ray` unset). */
void tile_work_item(__constant const rc_camera* cam, RC_SPHERE_SPACE const rc_sphere* spheres,
                    RC_LIGHT_SPACE const rc_light* lights, __constant const rc_camera_lo* cam_lo,
                    __global const rc_sphere_lo* spheres_lo, __global const rc_light_lo* lights_lo,
                    const tile_lists* lists, real_t first_ksm, real_t first_ksp, uint width,
                    uint height, uint tile, uint column0, uint row, __global uint* out,
                    primary_ray* ray, nearest_hit* hit)
{
    if (!tile_nearest_hit(cam, spheres, cam_lo, spheres_lo, lists, width, height, tile, column0,
                          row, ray, hit)) {
        *hit = nearest_hit_none();
        store_pixels(lvec3_uniform(uvec3_load(cam->background)), out);
        return;
    }
    store_pixels(shade_hits(cam, spheres, lights, lights_lo, hit, ray->dir, first_ksm, first_ksp),
                 out);
}

tile_lists lists_of(__global const uint* offsets, __global const rc_tile_entry* entries,
                    __global const uint* extended_offsets,
                    __global const rc_tile_entry* extended_entries)
{
    tile_lists l = {offsets, entries, extended_offsets, extended_entries};
    return l;
}

__kernel void render_tiles(__constant const rc_camera* cam,
                           RC_SPHERE_SPACE const rc_sphere* spheres,
                           RC_LIGHT_SPACE const rc_light* lights,
                           __constant const rc_camera_lo* cam_lo,
                           __global const rc_sphere_lo* spheres_lo,
                           __global const rc_light_lo* lights_lo, __global const uint* tile_offsets,
                           __global const rc_tile_entry* tile_entries,
                           __global const uint* extended_offsets,
                           __global const rc_tile_entry* extended_entries, real_t first_ksm,
                           real_t first_ksp, uint width, uint height, uint row_pitch,
                           uint tile_width, uint tile_height, uint tile_columns,
                           __global uint* pixels)
{
    const uint column0 = (uint)get_global_id(0) * RC_LANES;
    const uint row = (uint)get_global_id(1);
    if (row >= height || column0 >= width)
        return;
    const uint tile = (row / tile_height) * tile_columns + column0 / tile_width;
    const tile_lists lists = lists_of(tile_offsets, tile_entries, extended_offsets,
                                      extended_entries);
    primary_ray ray;
    nearest_hit hit;
    tile_work_item(cam, spheres, lights, cam_lo, spheres_lo, lights_lo, &lists, first_ksm,
                   first_ksp, width, height, tile, column0, row,
                   work_item_pixels(pixels, row_pitch, column0, row), &ray, &hit);
}
