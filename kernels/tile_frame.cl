/* The tiled kernels: a work-item tests only the spheres of its screen tile's list (host/
 * tiles/tile_binning.cpp), which holds every sphere whose silhouette can touch the tile,
 * front to back. Tiles are RC_TILE_WIDTH x RC_TILE_HEIGHT pixels (build constants, so a
 * work-item finds its tile without an integer division), numbered row-major from the
 * bottom left; RC_TILE_WIDTH is a multiple of RC_LANES, so a work-item's pixels share one
 * tile. In a build with the extended path each tile's list comes in two parts
 * (host/tiles/tile_list_split.h): the spheres in float, then those on the extended path,
 * each walked front to back in a loop of its own.
 *   render_tiles: the whole frame; same launch shape, arguments and output as
 *     render_frame, with the lists in place of the extended spheres' index list.
 *   render_tile_subset: only the tiles named in `tiles`, the ones whose lists hold sphere
 *     1, for a drag (kernels/drag_terms.cl has its passes); global size (RC_TILE_WIDTH /
 *     RC_LANES, RC_TILE_HEIGHT, tile count); the rest of the frame is left as it is. */

#include "entry_parameters.cl"
#include "extended_intersection.cl"
#include "trace.cl"
#include "drag_terms.cl"

/* A tile's list, in the two parts. */
typedef struct {
    __global const uint* offsets;
    __global const rc_tile_entry* entries;
    __global const uint* extended_offsets;
    __global const rc_tile_entry* extended_entries;
} tile_lists;

/* The RC_LANES pixels from (column0, row) of tile `tile`: shaded, or the background and
 * nothing else where the tile lists nothing. Where `terms` is not null, also what a drag
 * keeps of them, and where (kernels/drag_terms.cl). */
void tile_work_item(__constant const rc_camera* cam, RC_SPHERE_SPACE const rc_sphere* spheres,
                    RC_LIGHT_SPACE const rc_light* lights, __constant const rc_camera_lo* cam_lo,
                    __global const rc_sphere_lo* spheres_lo, __global const rc_light_lo* lights_lo,
                    const tile_lists* lists, real_t edited_ksm, real_t edited_ksp, uint width,
                    uint height, uint row_pitch, uint tile, uint column0, uint row,
                    __global uint* out, __global real_t* terms, __global int* spans,
                    const trace_inputs* traced)
{
    const uint begin = lists->offsets[tile];
    const uint end = lists->offsets[tile + 1];
#if RC_EXTENDED
    const uint extended_begin = lists->extended_offsets[tile];
    const uint extended_end = lists->extended_offsets[tile + 1];
    const int nothing_listed = begin == end && extended_begin == extended_end;
#else
    const int nothing_listed = begin == end;
#endif
    if (nothing_listed) {
        /* nothing can be seen here: the background, and nothing else (a traced drag's
         * record pass finds its index entry already marked as having no hit on the edited
         * sphere: host/render/traced_drag.cpp) */
        store_background(cam, out);
        if (terms)
            record_no_edited_sphere(terms, spans);
        return;
    }

    primary_ray ray = primary_ray_through(cam, column0, row, width, height);

    nearest_hit hit = nearest_hit_none();
    for (uint k = begin; k < end; ++k) {
        const rc_tile_entry entry = lists->entries[k];
        /* Every lane's hit lies before anything this entry or a later one can show. */
        if (RC_ALL(hit.t < (real_t)entry.nearest_t))
            break;
        intersect_sphere(&spheres[entry.sphere], (RC_MASK)entry.sphere, ray.eye, ray.dir, &hit);
    }
    const path_rays path = path_rays_for(&ray, cam, cam_lo);
#if RC_EXTENDED
    for (uint k = extended_begin; k < extended_end; ++k) {
        const rc_tile_entry entry = lists->extended_entries[k];
        if (RC_ALL(hit.t < (real_t)entry.nearest_t))
            break;
        intersect_flagged_sphere(spheres, spheres_lo, (RC_MASK)entry.sphere, &ray, &path, &hit);
    }
#endif

#if RC_TRACE
    if (traced) {
        trace_work_item(cam, spheres, lights, traced, &hit, path_direction(&path), edited_ksm,
                        edited_ksp, width, row_pitch, column0, row, out);
        return;
    }
#endif
    const lvec3 dir = path_direction(&path);
    store_pixels(shade_hits(cam, spheres, lights, lights_lo, &hit, dir, edited_ksm, edited_ksp),
                 out);
    if (terms)
        record_edited_sphere(lights, lights_lo, &hit, dir, terms, spans);
}

tile_lists lists_of(__global const uint* offsets, __global const rc_tile_entry* entries,
                    __global const uint* extended_offsets,
                    __global const rc_tile_entry* extended_entries)
{
    tile_lists l = {offsets, entries, extended_offsets, extended_entries};
    return l;
}

__kernel void render_tiles(RC_ENTRY_PARAMETERS)

{
    const uint column0 = RC_WORK_ITEM_COLUMN0;
    const uint row = RC_WORK_ITEM_ROW;
    if (row >= height || column0 >= width)
        return;
    const uint tile = (row / RC_TILE_HEIGHT) * tile_columns + column0 / RC_TILE_WIDTH;
    __global uint* out = work_item_pixels(pixels, row_pitch, column0, row);
#if RC_TRACE
    const trace_inputs traced = RC_TRACE_INPUTS_OF_ENTRY;
    if (reshaded(cam, spheres, lights, &traced.drag, edited_ksm, edited_ksp, column0, row,
                 row_pitch, out))
        return;
    const trace_inputs* trace = &traced;
#else
    const trace_inputs* trace = 0;
#endif
    const tile_lists lists = lists_of(tile_offsets, tile_entries, extended_offsets,
                                      extended_entries);
    tile_work_item(cam, spheres, lights, cam_lo, spheres_lo, lights_lo, &lists, edited_ksm,
                   edited_ksp, width, height, row_pitch, tile, column0, row, out, 0, 0, trace);
}

__kernel void render_tile_subset(RC_ENTRY_PARAMETERS, __global const uint* tiles,
                                 __global real_t* terms, __global int* spans, uint pass)

{
    const uint tile = tiles[get_global_id(2)];
    const uint column0 =
        (tile % tile_columns) * RC_TILE_WIDTH + (uint)get_global_id(0) * RC_LANES;
    const uint row = (tile / tile_columns) * RC_TILE_HEIGHT + (uint)get_global_id(1);
    if (row >= height || column0 >= width)
        return;
    __global uint* out = work_item_pixels(pixels, row_pitch, column0, row);
    if (pass == RC_PASS_RESHADE) {
        reshade_edited_sphere(cam, spheres, lights, edited_ksm, edited_ksp, terms, out);
        return;
    }

    const tile_lists lists = lists_of(tile_offsets, tile_entries, extended_offsets,
                                      extended_entries);
    const int record = pass == RC_PASS_RECORD;
    /* a traced program's drag runs in its frame kernels (kernels/traced_drag.cl): a drag's
     * tiles hold only where the edited sphere is seen directly, not its reflections */
    tile_work_item(cam, spheres, lights, cam_lo, spheres_lo, lights_lo, &lists, edited_ksm,
                   edited_ksp, width, height, row_pitch, tile, column0, row, out,
                   record ? terms : 0, record ? spans : 0, 0);
}
