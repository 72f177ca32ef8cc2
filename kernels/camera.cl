/* Camera: the primary ray through each lane's pixel centre (docs/spec.md, "Camera
 * and pixels"): u = (i + 0.5) / W, v = (j + 0.5) / H, P(u,v) bilinear over the viewport,
 * direction P - e. A work-item's lanes share a row, so v and everything that depends
 * only on v is computed once per work-item. */

#include "scene_memory.cl"
#include "extended_real.cl"

/* Unit direction of the ray from the eye through pixel columns `column` (one per lane)
 * of pixel row `row` (0 = bottom) of a width x height image. */
lvec3 camera_ray_direction(__constant const rc_camera* cam, vreal column, uint row, uint width,
                           uint height)
{
    const real_t v = ((real_t)row + (real_t)0.5) / (real_t)height;
    /* one division per work-item; u is then within an ulp of the exact quotient */
    const real_t inverse_width = (real_t)1 / (real_t)width;
    const vreal u = (column + (real_t)0.5) * inverse_width;

    const uvec3 eye = uvec3_load(cam->eye);
    const uvec3 p00 = uvec3_load(cam->p00);
    const uvec3 pu = uvec3_load(cam->pu);
    const uvec3 pv = uvec3_load(cam->pv);
    const uvec3 puv = uvec3_load(cam->puv);

    /* P(u,v) - e = (p00 + v pv - e) + u (pu + v puv) */
    const uvec3 row_start = {p00.x + v * pv.x - eye.x, p00.y + v * pv.y - eye.y,
                             p00.z + v * pv.z - eye.z};
    const uvec3 row_step = {pu.x + v * puv.x, pu.y + v * puv.y, pu.z + v * puv.z};

    lvec3 d = {row_start.x + u * row_step.x, row_start.y + u * row_step.y,
               row_start.z + u * row_step.z};
    return lvec3_normalize(d);
}

/* A work-item's rays: from the eye along each lane's unit direction, in the kernel's
 * arithmetic. A build with RC_EXTENDED also keeps the pixels, so that a sphere that needs
 * the extended path can form the same rays in xreal (kernels/extended_intersection.cl).
 * It forms them each time rather than keeping them: on llvmpipe, 24 more registers per lane
 * held across the sphere loop slow every frame of such a build (docs/experiments.md). */
typedef struct {
    uvec3 eye;
    lvec3 dir;
#if RC_EXTENDED
    vreal column;
    uint row, width, height;
#endif
} primary_ray;

/* The pixel columns of a work-item's lanes, from its first, column0 < width.
 * Workaround (Intel CPU runtime 2021.2): where that runtime vectorises a kernel across
 * work-items (render_frame at 1 lane, on AVX2), a float it finds linear in the work-item
 * id, such as u = (column + 0.5) / width, is computed for the first work-items only and then
 * stepped by their difference: a running float sum that drifts by ulps from the product
 * along a row, so that its render_frame and its (unvectorised) render_tiles differ in the
 * last bit of their pixels. Clamping the column to the image, a no-op here, is an
 * operation its analysis does not see through, so every work-item forms its own u
 * (tests/tile_kernel_test.cpp, on Intel's runtime). */
vreal pixel_columns(uint column0, uint width)
{
    return to_vreal(RC_LANE_INDEX) + (real_t)min(column0, width - 1u);
}

primary_ray primary_ray_through(__constant const rc_camera* cam, uint column0, uint row,
                                uint width, uint height)
{
    const vreal column = pixel_columns(column0, width);
    primary_ray ray;
    ray.eye = uvec3_load(cam->eye);
    ray.dir = camera_ray_direction(cam, column, row, width, height);
#if RC_EXTENDED
    ray.column = column;
    ray.row = row;
    ray.width = width;
    ray.height = height;
#endif
    return ray;
}
