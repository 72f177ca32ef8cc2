/* Ray/sphere intersection in the better-conditioned form of Haines, Guenther and
 * Akenine-Moeller ("Precision Improvements for Ray/Sphere Intersection", Ray Tracing
 * Gems, 2019), which is algebraically the spec's quadratic with the corrected
 * discriminant:
 *   f = e - c, d unit, b = -f.d, l = f + b d (centre to the ray's closest point)
 *   discriminant  r^2 - |l|^2        (instead of b^2 - (f.f - r^2), which cancels)
 *   roots         b -/+ sqrt(disc), the smaller one as (f.f - r^2) / q, q = b + sign(b) sqrt
 * and the hit point is kept relative to the centre, l -/+ sqrt(disc) d, so the normal
 * does not inherit the rounding error of a large t. */

#include "camera.cl"

/* What the nearest hit so far looks like, one value per lane. */
typedef struct {
    vreal t;      /* ray parameter of the hit; RC_NO_HIT where none */
    lvec3 normal; /* unit outward normal at the hit */
    lvec3 point;  /* the hit point, centre + (hit - centre) */
#if RC_EXTENDED
    lvec3 point_lo; /* what rounding `point` to float dropped; zero for a float sphere's hit */
#endif
    vmask sphere; /* index of the sphere hit, -1 where none */
} nearest_hit;

#define RC_NO_HIT INFINITY

nearest_hit nearest_hit_none(void)
{
    nearest_hit h;
    h.t = (vreal)(RC_NO_HIT);
    /* each member set on its own. Workaround (PoCL 3.1, AVX-512): a copied 3-vector is
     * moved in halves and read back whole, which stalls every work-item on the store
     * (docs/experiments.md) */
    h.normal.x = h.normal.y = h.normal.z = (vreal)(0);
    h.point.x = h.point.y = h.point.z = (vreal)(0);
#if RC_EXTENDED
    h.point_lo.x = h.point_lo.y = h.point_lo.z = (vreal)(0);
#endif
    h.sphere = (vmask)(-1);
    return h;
}

/* Takes `found`'s hit in the lanes where it crosses, lies ahead of the eye and is nearer
 * than `best`'s (of equal ones the lower sphere index). */
void keep_nearer(nearest_hit* best, const nearest_hit* found, vmask crosses)
{
    const vmask nearer =
        crosses & (found->t > (real_t)0) &
        ((found->t < best->t) | ((found->t == best->t) & (found->sphere < best->sphere)));
    best->t = select(best->t, found->t, nearer);
    best->normal = lvec3_select(best->normal, found->normal, nearer);
    best->point = lvec3_select(best->point, found->point, nearer);
#if RC_EXTENDED
    best->point_lo = lvec3_select(best->point_lo, found->point_lo, nearer);
#endif
    best->sphere = select(best->sphere, found->sphere, nearer);
}

/* Each ray's closest point to the centre, relative to it: l = f + b d, with f = e - c and
 * b = -f.d the point's ray parameter. */
lvec3 closest_to_center(uvec3 f, vreal b, lvec3 dir)
{
    lvec3 l = {f.x + b * dir.x, f.y + b * dir.y, f.z + b * dir.z};
    return l;
}

/* Folds sphere `index` into `best` for the rays from `eye` along unit `dir`. The nearest
 * hit wins, and of equal ones the lowest index: so the spheres may be visited in any
 * order (the tile lists go front to back) and give the pixels of the all-spheres loop in
 * index order with a strict "nearer" test. Inlined: PoCL made it a call taking `best`
 * through memory, and every frame was slower (docs/experiments.md). */
RC_ALWAYS_INLINE void intersect_sphere(RC_SPHERE_SPACE const rc_sphere* s, RC_MASK index,
                                       uvec3 eye, lvec3 dir, nearest_hit* best)
{
    const uvec3 center = sphere_vec3(s->center);
    const uvec3 f = uvec3_sub(eye, center);
    const real_t radius = (real_t)s->radius;
    const real_t r2 = radius * radius;
    const real_t c = uvec3_dot(f, f) - r2; /* < 0: the eye is inside */

    const vreal b = -lvec3_dot_uniform(dir, f);
#if RC_TEXTBOOK_ROOTS
    /* The assignment's form (fast mode): t = b -/+ sqrt(b^2 - c), hit - centre = f + t d.
     * Cheaper, and wrong by whole pixels once |f| is large next to the radius. */
    const vreal disc = b * b - c;
    const vmask crosses = disc >= (real_t)0;
    if (!RC_ANY(crosses))
        return;
    const vreal root = sqrt(fmax(disc, (vreal)(0)));
    const vreal t_near = b - root;
    const vmask use_near = t_near > (real_t)0;
    const vreal t = select(b + root, t_near, use_near);
    const lvec3 f_lanes = {(vreal)(f.x), (vreal)(f.y), (vreal)(f.z)};
    const lvec3 from_center = lvec3_madd(f_lanes, t, dir);
#else
    const lvec3 closest = closest_to_center(f, b, dir);
    const vreal disc = r2 - lvec3_dot(closest, closest);
    const vmask crosses = disc >= (real_t)0;
    /* A sphere covers a small part of the image: where none of this work-item's rays
     * crosses it, skip the square root, the division and the bookkeeping (a uniform
     * branch, so the code stays vector). */
    if (!RC_ANY(crosses))
        return;
    const vreal root = sqrt(fmax(disc, (vreal)(0)));

    const vreal q = b + copysign(root, b);
    const vreal t_a = q;
    const vreal t_b = c / q; /* q == 0 only when b == 0 == root: c >= 0, a miss */
    const vreal t_near = fmin(t_a, t_b);
    const vreal t_far = fmax(t_a, t_b);
    const vmask use_near = t_near > (real_t)0;
    const vreal t = select(t_far, t_near, use_near);

    /* hit - centre: the near root lies `root` before the closest point, the far one after */
    const vreal along = select(root, -root, use_near);
    const lvec3 from_center = lvec3_madd(closest, along, dir);
#endif

    nearest_hit found;
    found.t = t;
    found.normal = lvec3_scale(from_center, (vreal)((real_t)1 / radius));
    const lvec3 point = {center.x + from_center.x, center.y + from_center.y,
                         center.z + from_center.z};
    found.point = point;
#if RC_EXTENDED
    found.point_lo.x = found.point_lo.y = found.point_lo.z = (vreal)(0);
#endif
    found.sphere = (vmask)(index);
    keep_nearer(best, &found, crosses);
}
