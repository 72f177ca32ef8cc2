/* The parameters every entry kernel takes first, in this order, so that the host sets
 * each one once for all of them (host/render/frame_kernels.h names them). A kernel
 * ignores what it does not use: render_frame the tile lists, the tiled kernels the
 * extended spheres' index list, a build without RC_TRACE everything from `mirrors` on.
 *   cam .. lights_lo: the scene (kernels/scene_memory.cl) and the extended path's
 *     remainders of it (kernels/extended_real.cl);
 *   sphere_count: the spheres every-sphere loops test (scene_sphere_count);
 *   extended_spheres, extended_count: the spheres on the extended path, for render_frame;
 *   tile_offsets .. tile_columns: the tile lists (kernels/tile_frame.cl);
 *   edited_ksm, edited_ksp: the edited sphere's ksm and ksp (RC_EDITED_SPHERE), a drag's values;
 *   width, height, row_pitch, pixels: the frame (kernels/pixels.cl);
 *   mirrors, bvh_nodes, bvh_spheres, light_offsets, light_entries, caster_offsets, casters,
 *     ray_counts, count_rays: each sphere's kr, the secondary rays' BVH where RC_BVH
 *     (kernels/bvh.cl), the point lights' cell lists where RC_LIGHT_LISTS
 *     (kernels/light_lists.cl), the spheres that can hide each light from another where not
 *     RC_BVH (host/accel/shadow_casters.h), and where a traced frame counts its rays where
 *     count_rays is not 0 (kernels/trace.cl);
 *   drag_slot_of_item .. drag_pass: a traced drag's memory and pass (kernels/traced_drag.cl);
 *   first_column, first_row: the work-item that global id (0, 0) renders, (0, 0) but in a
 *     traced drag's reshade, which launches only the work-items that meet the edited sphere
 *     (host/render/traced_drag.h); render_tile_subset finds its own. */

#include "scene_memory.cl"
#define RC_ENTRY_PARAMETERS                                                                    \
    __constant const rc_camera *cam, RC_SPHERE_SPACE const rc_sphere *spheres,                 \
        RC_LIGHT_SPACE const rc_light *lights, __constant const rc_camera_lo *cam_lo,          \
        __global const rc_sphere_lo *spheres_lo, __global const rc_light_lo *lights_lo,        \
        uint sphere_count, __global const uint *extended_spheres, uint extended_count,         \
        __global const uint *tile_offsets, __global const rc_tile_entry *tile_entries,         \
        __global const uint *extended_offsets, __global const rc_tile_entry *extended_entries, \
        uint tile_columns, real_t edited_ksm, real_t edited_ksp, uint width, uint height,        \
        uint row_pitch, __global uint *pixels, __global const RC_REAL *mirrors,                \
        __global const rc_bvh_node *bvh_nodes, __global const uint *bvh_spheres,               \
        __global const uint *light_offsets, __global const rc_tile_entry *light_entries,       \
        __global const uint *caster_offsets, __global const uint *casters,                     \
        __global uint *ray_counts, uint count_rays, __global int *drag_slot_of_item,           \
        __global real_t *drag_slots, uint drag_capacity, __global uint *drag_next_slot,        \
        __global int *drag_rect, uint drag_pass, uint first_column, uint first_row

/* The first pixel of an entry kernel's work-item (RC_LANES of one row): its column and row.
 * Only a traced program launches a part of the frame. */
#if RC_TRACE
#define RC_WORK_ITEM_COLUMN0 (((uint)get_global_id(0) + first_column) * RC_LANES)
#define RC_WORK_ITEM_ROW ((uint)get_global_id(1) + first_row)
#else
#define RC_WORK_ITEM_COLUMN0 ((uint)get_global_id(0) * RC_LANES)
#define RC_WORK_ITEM_ROW ((uint)get_global_id(1))
#endif
