/* The all-spheres kernel: every work-item tests every sphere, in index order. The host
 * uses it where its measured cost rule says the tile lists cannot pay for themselves, and
 * the tests compare the tiled kernel with it bit for bit.
 * One work-item shades RC_LANES neighbouring pixels of one row.
 * Global size: (row_pitch / RC_LANES rounded up to the work-group size, height rounded
 * up likewise), or a traced drag's rectangle of work-items likewise (RC_WORK_ITEM_COLUMN0);
 * work-items past the image return at once.
 * Output: RGBA8, row 0 at the bottom (docs/spec.md's j), row_pitch pixels per row.
 * Build-time constants: RC_SPHERE_COUNT for a small scene (the loop is then unrolled);
 * otherwise the count is the `sphere_count` argument, so build time never grows with the
 * scene. The spheres on the extended path are listed in `extended_spheres` (none in a
 * build without it) and walked after the others. */

#include "entry_parameters.cl"
#include "extended_intersection.cl"
#include "trace.cl"

__kernel void render_frame(RC_ENTRY_PARAMETERS)
{
    const uint column0 = RC_WORK_ITEM_COLUMN0;
    const uint row = RC_WORK_ITEM_ROW;
    if (row >= height || column0 >= width)
        return;
    const int count = scene_sphere_count(sphere_count);
    __global uint* out = work_item_pixels(pixels, row_pitch, column0, row);
#if RC_TRACE
    const trace_inputs traced = RC_TRACE_INPUTS_OF_ENTRY;
    if (reshaded(cam, spheres, lights, &traced.drag, edited_ksm, edited_ksp, column0, row,
                 row_pitch, out))
        return;
#endif

    primary_ray ray = primary_ray_through(cam, column0, row, width, height);

    nearest_hit hit = nearest_hit_none();
    for (int k = 0; k < count; ++k) {
#if RC_EXTENDED
        if (spheres_lo[k].extended) /* in the loop below */
            continue;
#endif
        intersect_sphere(&spheres[k], k, ray.eye, ray.dir, &hit);
    }
    const path_rays path = path_rays_for(&ray, cam, cam_lo);
    for (uint e = 0; e < extended_count; ++e)
        intersect_flagged_sphere(spheres, spheres_lo, (RC_MASK)extended_spheres[e], &ray, &path,
                                 &hit);
#if RC_TRACE
    trace_work_item(cam, spheres, lights, &traced, &hit, path_direction(&path), edited_ksm,
                    edited_ksp, width, row_pitch, column0, row, out);
#else
    store_pixels(shade_hits(cam, spheres, lights, lights_lo, &hit, path_direction(&path),
                            edited_ksm, edited_ksp),
                 out);
#endif
}
