/* The frame kernel: one work-item shades RC_LANES neighbouring pixels of one row.
 * Global size: (row_pitch / RC_LANES rounded up to the work-group size, height rounded
 * up likewise); work-items past the image return at once.
 * Output: RGBA8, row 0 at the bottom (spec-notes' j), row_pitch pixels per row.
 * Build-time constants: RC_SPHERE_COUNT >= 1, RC_DIRECTIONAL_COUNT, RC_POINT_COUNT. */

vuint channel_byte(vreal value)
{
    const vreal clamped = clamp(value, (vreal)(0), (vreal)(1));
    return to_vuint(clamped * (real_t)RC_CHANNEL_MAX + (real_t)0.5);
}

void store_pixels(lvec3 rho, __global uint* out)
{
    const vuint rgba = channel_byte(rho.x) | (channel_byte(rho.y) << 8) |
                       (channel_byte(rho.z) << 16) | (vuint)(RC_ALPHA_OPAQUE << 24);
    RC_STORE(rgba, out);
}

__kernel void render_frame(__constant const rc_camera* cam, __constant const rc_sphere* spheres,
                           __constant const rc_light* lights, float first_ksm, float first_ksp,
                           uint width, uint height, uint row_pitch, __global uint* pixels)
{
    const uint column0 = (uint)get_global_id(0) * RC_LANES;
    const uint row = (uint)get_global_id(1);
    if (row >= height || column0 >= width)
        return;

    const vreal column = to_vreal(RC_LANE_INDEX) + (real_t)column0;
    const lvec3 dir = camera_ray_direction(cam, column, row, width, height);
    const uvec3 eye = uvec3_load(cam->eye);

    nearest_hit hit = nearest_hit_none();
    for (int k = 0; k < RC_SPHERE_COUNT; ++k)
        intersect_sphere(&spheres[k], k, eye, dir, &hit);

    const uvec3 bg = uvec3_load(cam->background);
    lvec3 rho = lvec3_uniform(bg);
    const vmask missed = hit.sphere < (vmask)(0);
    /* Most runs of pixels in a sparse scene see only background: one uniform branch per
     * work-item (not per lane, so the code stays vector) skips their shading. */
    if (RC_ANY(~missed)) {
        const lane_material m = gather_material(spheres, hit.sphere, first_ksm, first_ksp);
        rho = lvec3_select(shade(cam, lights, &hit, &m, dir), rho, missed);
    }
    store_pixels(rho, pixels + (size_t)row * row_pitch + column0);
}
