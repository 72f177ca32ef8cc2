/* The tiled kernels: a work-item tests only the spheres of its screen tile's list (host/
 * tiles/tile_binning.cpp), which holds every sphere whose silhouette can touch the tile,
 * front to back. Tiles are tile_width x tile_height pixels, numbered row-major from the
 * bottom left; tile_width is a multiple of RC_LANES, so a work-item's pixels share one
 * tile.
 *   render_tiles: the whole frame; same launch shape, arguments and output as
 *     render_frame, plus the lists.
 *   render_tile_subset: only the tiles named in `tiles` (a drag redraws the tiles where
 *     sphere 1 can be seen); global size (tile_width / RC_LANES, tile_height, tile count),
 *     the rest of the frame is left as it is. */

/* The RC_LANES pixels from (column0, row) of tile `tile`. */
void tile_work_item(__constant const rc_camera* cam, RC_SPHERE_SPACE const rc_sphere* spheres,
                    RC_LIGHT_SPACE const rc_light* lights, __constant const rc_camera_lo* cam_lo,
                    __global const rc_sphere_lo* spheres_lo, __global const rc_light_lo* lights_lo,
                    __global const uint* tile_offsets,
                    __global const rc_tile_entry* tile_entries, real_t first_ksm,
                    real_t first_ksp, uint width, uint height, uint tile, uint column0, uint row,
                    __global uint* out)
{
    const uint begin = tile_offsets[tile];
    const uint end = tile_offsets[tile + 1];
    if (begin == end) { /* nothing can be seen here: the background, and nothing else */
        store_pixels(lvec3_uniform(uvec3_load(cam->background)), out);
        return;
    }

    const vreal column = to_vreal(RC_LANE_INDEX) + (real_t)column0;
    primary_ray ray = primary_ray_through(cam, column, row, width, height);

    nearest_hit hit = nearest_hit_none();
    for (uint k = begin; k < end; ++k) {
        const rc_tile_entry entry = tile_entries[k];
        /* Every lane's hit lies before anything this entry or a later one can show. */
        if (RC_ALL(hit.t < (real_t)entry.nearest_t))
            break;
        intersect_scene_sphere(spheres, spheres_lo, cam, cam_lo, (RC_MASK)entry.sphere, &ray,
                               &hit);
    }

    store_pixels(shade_hits(cam, spheres, lights, lights_lo, &hit, ray.dir, first_ksm, first_ksp),
                 out);
}

__kernel void render_tiles(__constant const rc_camera* cam,
                           RC_SPHERE_SPACE const rc_sphere* spheres,
                           RC_LIGHT_SPACE const rc_light* lights,
                           __constant const rc_camera_lo* cam_lo,
                           __global const rc_sphere_lo* spheres_lo,
                           __global const rc_light_lo* lights_lo, __global const uint* tile_offsets,
                           __global const rc_tile_entry* tile_entries, real_t first_ksm,
                           real_t first_ksp, uint width, uint height, uint row_pitch,
                           uint tile_width, uint tile_height, uint tile_columns,
                           __global uint* pixels)
{
    const uint column0 = (uint)get_global_id(0) * RC_LANES;
    const uint row = (uint)get_global_id(1);
    if (row >= height || column0 >= width)
        return;
    const uint tile = (row / tile_height) * tile_columns + column0 / tile_width;
    tile_work_item(cam, spheres, lights, cam_lo, spheres_lo, lights_lo, tile_offsets, tile_entries,
                   first_ksm, first_ksp, width, height, tile, column0, row,
                   work_item_pixels(pixels, row_pitch, column0, row));
}

__kernel void render_tile_subset(__constant const rc_camera* cam,
                                 RC_SPHERE_SPACE const rc_sphere* spheres,
                                 RC_LIGHT_SPACE const rc_light* lights,
                                 __constant const rc_camera_lo* cam_lo,
                                 __global const rc_sphere_lo* spheres_lo,
                                 __global const rc_light_lo* lights_lo,
                                 __global const uint* tile_offsets,
                                 __global const rc_tile_entry* tile_entries, real_t first_ksm,
                                 real_t first_ksp, uint width, uint height, uint row_pitch,
                                 uint tile_width, uint tile_height, uint tile_columns,
                                 __global uint* pixels, __global const uint* tiles)
{
    const uint tile = tiles[get_global_id(2)];
    const uint column0 = (tile % tile_columns) * tile_width + (uint)get_global_id(0) * RC_LANES;
    const uint row = (tile / tile_columns) * tile_height + (uint)get_global_id(1);
    if (row >= height || column0 >= width)
        return;
    tile_work_item(cam, spheres, lights, cam_lo, spheres_lo, lights_lo, tile_offsets, tile_entries,
                   first_ksm, first_ksp, width, height, tile, column0, row,
                   work_item_pixels(pixels, row_pitch, column0, row));
}
