/* The extended path. In a build with RC_EXTENDED the host marks the spheres that float
 * cannot render (rc_sphere_lo.extended, from the conditioning model, per camera and image
 * size) and lists them apart; those take the steps the model says float gets wrong in
 * xreal (kernels/extended_real.cl):
 *   the ray's direction (formed again from the viewport, and normalised, in xreal),
 *   f = e - c from the full inputs (hi + lo), b = -f.d, the closest point l = f + b d,
 *   the discriminant r^2 - |l|^2, the clearance |f|^2 - r^2, the roots, and
 *   hit - centre = l -/+ sqrt(disc) d, the hit point itself (hi and lo, for the light
 *   vectors of point lights: kernels/shading.cl).
 * The result is rounded to float from there on: normals, t for the nearest-hit test
 * and shading are well-conditioned once those inputs are right. */

#include "intersection.cl"
#include "extended_real.cl"

#if RC_EXTENDED

/* Whether some lane's ray may cross sphere `s`: float's test, with room for float's error,
 * so that the extended path runs only where a ray can hit (a tiny sphere is flagged for
 * the pixels it covers, and most work-items meet it only to miss). The float closest point
 * is within `slack` of the exact one: e - c, b = -f.d and the direction's rounding each
 * move it by a few epsilon of the largest coordinate, and RC_CROSSING_SLACK epsilons of
 * |e| + |c| (L1 norms, which bound |e - c|) cover them with a wide margin. A crossing ray
 * has |l| <= r, so its float |l|^2 - r^2 is at most 2 (r + slack) slack, plus the rounding
 * of the squares themselves. */
#define RC_CROSSING_SLACK 32.0f
#define RC_SQUARE_ROUNDINGS 4.0f

int may_cross(RC_SPHERE_SPACE const rc_sphere* s, const primary_ray* ray)
{
    const uvec3 center = sphere_vec3(s->center);
    const uvec3 f = uvec3_sub(ray->eye, center);
    const real_t radius = (real_t)s->radius;
    const vreal b = -lvec3_dot_uniform(ray->dir, f);
    const lvec3 closest = closest_to_center(f, b, ray->dir);
    const vreal excess = lvec3_dot(closest, closest) - radius * radius;
    const real_t scale = fabs(ray->eye.x) + fabs(ray->eye.y) + fabs(ray->eye.z) + fabs(center.x) +
                         fabs(center.y) + fabs(center.z);
    const real_t slack = RC_CROSSING_SLACK * FLT_EPSILON * scale;
    const real_t reach = radius + slack;
    const real_t room =
        (real_t)2 * reach * slack + RC_SQUARE_ROUNDINGS * FLT_EPSILON * reach * reach;
    return RC_ANY(excess <= room);
}

/* The work-item's rays in xreal: the eye, and unit directions formed from the viewport
 * as camera_ray_direction forms them. */
typedef struct {
    xvec3 eye, dir;
} extended_ray;

extended_ray extended_ray_for(const primary_ray* ray, __constant const rc_camera* cam,
                              __constant const rc_camera_lo* lo)
{
    const xreal v = xr_div(xr_lanes((vreal)((real_t)ray->row + (real_t)0.5)),
                           xr_lanes((vreal)((real_t)ray->height)));
    const xreal u =
        xr_div(xr_lanes(ray->column + (real_t)0.5), xr_lanes((vreal)((real_t)ray->width)));
    const xvec3 p00 = xvec3_parts(uvec3_load(cam->p00), uvec3_load(lo->p00));
    const xvec3 pu = xvec3_parts(uvec3_load(cam->pu), uvec3_load(lo->pu));
    const xvec3 pv = xvec3_parts(uvec3_load(cam->pv), uvec3_load(lo->pv));
    const xvec3 puv = xvec3_parts(uvec3_load(cam->puv), uvec3_load(lo->puv));
    extended_ray r;
    r.eye = xvec3_parts(uvec3_load(cam->eye), uvec3_load(lo->eye));

    /* P(u,v) - e = (p00 + v pv - e) + u (pu + v puv), as camera_ray_direction has it */
    const xvec3 row_start = xvec3_sub(xvec3_madd(p00, v, pv), r.eye);
    const xvec3 row_step = xvec3_madd(pu, v, puv);
    const xvec3 d = xvec3_madd(row_start, u, row_step);
    const xreal inverse_length = xr_div(xr_lanes((vreal)(1)), xr_sqrt(xvec3_dot(d, d)));
    r.dir = xvec3_scale(d, inverse_length);
    return r;
}

void intersect_sphere_extended(RC_SPHERE_SPACE const rc_sphere* s, __global const rc_sphere_lo* lo,
                               RC_MASK index, const extended_ray* ray, nearest_hit* best)
{
    const xvec3 center = xvec3_parts(sphere_vec3(s->center), remainder_vec3(lo->center));
    const xvec3 dir = ray->dir;
    const xvec3 f = xvec3_sub(ray->eye, center);
    const xreal radius = xr_parts((real_t)s->radius, lo->radius);
    const xreal r2 = xr_mul(radius, radius);
    const xreal c = xr_sub(xvec3_dot(f, f), r2); /* < 0: the eye is inside */

    const xreal b = xr_neg(xvec3_dot(dir, f));
    const xvec3 closest = xvec3_madd(f, b, dir);
    const xreal disc = xr_sub(r2, xvec3_dot(closest, closest));
    const vmask crosses = xr_at_least_zero(disc);
    if (!RC_ANY(crosses))
        return;
    const xreal root = xr_sqrt(disc);

    const xreal q = xr_add(b, xr_select(root, xr_neg(root), xr_sign_negative(b)));
    const xreal t_a = q;
    const xreal t_b = xr_div(c, q); /* q == 0 only when b == 0 == root: c >= 0, a miss */
    const vmask a_first = xr_less(t_a, t_b);
    const xreal t_near = xr_select(t_b, t_a, a_first);
    const xreal t_far = xr_select(t_a, t_b, a_first);
    const vmask use_near = xr_less(xr_lanes((vreal)(0)), t_near);
    const xreal t = xr_select(t_far, t_near, use_near);

    const xreal along = xr_select(root, xr_neg(root), use_near);
    const xvec3 from_center = xvec3_madd(closest, along, dir);
    const xvec3 point = xvec3_add(center, from_center);

    nearest_hit found;
    found.t = xr_round(t);
    found.normal = lvec3_scale(xvec3_round(from_center), (vreal)((real_t)1 / (real_t)s->radius));
    found.point = xvec3_round(point);
    found.point_lo = xvec3_round(xvec3_sub(point, xvec3_lanes(found.point)));
    found.sphere = (vmask)(index);
    keep_nearer(best, &found, crosses);
}

#endif

/* A work-item's eye rays as its hits are shaded and its paths start. With the extended
 * path, the extended rays, formed once for the flagged spheres and for the direction that
 * shading and reflection take, their rounding: float's own, formed from the viewport's
 * corners less the eye, keeps only float's spacing at the eye's distance from 0 (with the
 * eye at 1e5 and the viewport 0.2 from it, a few per cent, which moves highlights). */
typedef struct {
#if RC_EXTENDED
    extended_ray x;
#else
    lvec3 dir;
#endif
} path_rays;

path_rays path_rays_for(const primary_ray* ray, __constant const rc_camera* cam,
                        __constant const rc_camera_lo* cam_lo)
{
    path_rays p;
#if RC_EXTENDED
    p.x = extended_ray_for(ray, cam, cam_lo);
#else
    p.dir = ray->dir;
#endif
    return p;
}

lvec3 path_direction(const path_rays* p)
{
#if RC_EXTENDED
    return xvec3_round(p->x.dir);
#else
    return p->dir;
#endif
}

/* Sphere k, which the host flagged for the extended path, along the work-item's extended
 * rays `path`. The kernels call it from a loop over the flagged spheres alone (the
 * all-spheres loop skips them, the tile lists hold them apart): llvmpipe, which runs 8
 * work-items in one SIMD register and both sides of a branch under a mask, would slow every
 * sphere test of a build with the path if the two paths shared one loop
 * (docs/experiments.md). */
void intersect_flagged_sphere(RC_SPHERE_SPACE const rc_sphere* spheres,
                              __global const rc_sphere_lo* spheres_lo, RC_MASK k,
                              const primary_ray* ray, const path_rays* path, nearest_hit* best)
{
#if RC_EXTENDED
    if (may_cross(&spheres[k], ray))
        intersect_sphere_extended(&spheres[k], &spheres_lo[k], k, &path->x, best);
#endif
}
