/* The two queries every secondary ray makes, one sphere at a time: where a ray first meets
 * a sphere (closest hit) and whether a sphere lies on a segment (occlusion). The loops over
 * the spheres, every sphere or a BVH's leaves, are kernels/trace.cl's and kernels/bvh.cl's.
 * A ray that leaves a sphere's surface names it: its roots there are 0 and 2b exactly
 * (|o - c| = R, unit d, b = -(o - c).d), so only 2b counts. That is exact for spheres: no
 * offset, no acne, no self-reflection, at any scale. */

#include "intersection.cl"

#if RC_TRACE

/* One ray per lane: origin, unit direction, and the sphere it leaves (-1: none); for a
 * shadow ray towards a point light, that light's position, the same in every lane, and the
 * largest square of the lanes' distances to it (shadow_segment_longest), else 0: with them
 * occlusion_test tests a sphere near the light from the light (RC_FROM_LIGHT_RATIO).
 * With the extended path (RC_EXTENDED) the origin and the light are float-float positions,
 * hi + lo: a ray leaving a sphere far from 0 then starts where the sphere is, not a float's
 * spacing there away, and every vector from a centre (origin_from_center) is accurate to
 * float's rounding of its own length, as an eye ray's is from an eye at 0. */
typedef struct {
    lvec3 origin;
    lvec3 dir;
    vmask leaving;
    uvec3 light;
    real_t longest_squared;
#if RC_EXTENDED
    lvec3 origin_lo; /* what rounding `origin` to float dropped (nearest_hit.point_lo) */
    uvec3 light_lo;
#endif
} lane_ray;

/* A shadow ray's longest_squared: the largest t_max^2 of the lanes towards a point light at
 * t_max, so that one scalar compare a sphere tells whether any lane's test of it takes the
 * light's end (a NaN lane's compare is false either way). */
real_t shadow_segment_longest(vreal t_max)
{
    return lanes_largest(t_max * t_max);
}

/* The roots along each lane's ray that count for one sphere, ascending, and whether
 * there are any. The well-conditioned form of kernels/intersection.cl, with lane origins. */
typedef struct {
    vreal near_t, far_t;
    vmask crosses;
} lane_roots;

/* Whether each lane's ray can meet sphere `index`: it leaves it, or its line passes within
 * the radius (the discriminant of kernels/intersection.cl's form). Cheap, so that the
 * queries skip the roots' square root and division where no asking lane crosses. */
typedef struct {
    lvec3 from_center; /* o - c */
    vreal b;           /* -(o - c).d: the parameter of the line's point nearest the centre */
    vreal disc;        /* R^2 - |o - c + b d|^2 */
    vmask leaves, crosses;
} lane_crossing;

/* The crossing of a line from o along unit `dir` with sphere `index`, `from_center` o - c. */
lane_crossing crossing_from(RC_SPHERE_SPACE const rc_sphere* s, RC_MASK index, lvec3 from_center,
                            lvec3 dir, vmask leaving)
{
    const real_t radius = (real_t)s->radius;
    lane_crossing x;
    x.from_center = from_center;
    x.b = -lvec3_dot(dir, x.from_center);
    const lvec3 closest = lvec3_madd(x.from_center, x.b, dir);
    x.disc = radius * radius - lvec3_dot(closest, closest);
    x.leaves = leaving == (vmask)(index);
    x.crosses = (x.disc >= (real_t)0) | x.leaves;
    return x;
}

/* o - c, from a centre c (its remainder `c_lo` with the extended path) to each lane's ray
 * origin. */
lvec3 origin_from_center(const lane_ray* ray, uvec3 c, uvec3 c_lo)
{
    lvec3 f = {ray->origin.x - c.x, ray->origin.y - c.y, ray->origin.z - c.z};
#if RC_EXTENDED
    /* an origin by a sphere far from 0: the high parts cancel, the remainders are what is
     * left (towards_light of kernels/shading.cl does the same for a light) */
    f.x += ray->origin_lo.x - c_lo.x;
    f.y += ray->origin_lo.y - c_lo.y;
    f.z += ray->origin_lo.z - c_lo.z;
#endif
    return f;
}

#if RC_EXTENDED
/* What rounding a + b to `sum` dropped, exactly (Knuth's two-sum, which needs no order of
 * a and b; FP_CONTRACT cannot fuse it, having no product). */
vreal sum_error(real_t a, vreal b, vreal sum)
{
    const vreal b_part = sum - a;
    const vreal a_part = sum - b_part;
    return ((vreal)(a) - a_part) + (b - b_part);
}
#endif

/* Sphere k's centre remainder where the extended path needs it, else zeros (unread). */
uvec3 center_lo_of(__global const rc_sphere_lo* spheres_lo, int k)
{
#if RC_EXTENDED
    return remainder_vec3(spheres_lo[k].center);
#else
    const uvec3 none = {(real_t)0, (real_t)0, (real_t)0};
    return none;
#endif
}

lane_crossing lane_sphere_crossing(RC_SPHERE_SPACE const rc_sphere* s, uvec3 c_lo,
                                   RC_MASK index, const lane_ray* ray)
{
    return crossing_from(s, index, origin_from_center(ray, sphere_vec3(s->center), c_lo),
                         ray->dir, ray->leaving);
}

/* The roots along each lane's ray that count, ascending, where `x` crosses, for the lanes
 * `asking`. Where those lanes meet only the sphere they leave (a reflected ray from a
 * sphere that no other sphere's silhouette covers), its root 2b is all there is. */
lane_roots lane_sphere_roots(RC_SPHERE_SPACE const rc_sphere* s, const lane_crossing* x,
                             vmask asking)
{
    const real_t radius = (real_t)s->radius;
    const lvec3 f = x->from_center;
    if (!RC_ANY(asking & (x->disc >= (real_t)0) & ~x->leaves)) {
        lane_roots r;
        r.near_t = r.far_t = (real_t)2 * x->b;
        r.crosses = x->leaves;
        return r;
    }
    const vreal root = sqrt(fmax(x->disc, (vreal)(0)));
    const vreal q = x->b + copysign(root, x->b);
    const vreal c_term = lvec3_dot(f, f) - radius * radius;
    /* q == 0 only where b == 0 == root: a tangent at the origin, which counts as no root */
    const vmask q_zero = q == (real_t)0;
    const vreal t_a = q;
    const vreal t_b = select(c_term / q, (vreal)(0), q_zero);
    lane_roots r;
    r.near_t = fmin(t_a, t_b);
    r.far_t = fmax(t_a, t_b);
    r.crosses = (x->disc >= (real_t)0) & ~q_zero;
    const vreal other = (real_t)2 * x->b;
    r.near_t = select(r.near_t, other, x->leaves);
    r.far_t = select(r.far_t, other, x->leaves);
    r.crosses = select(r.crosses, (vmask)(-1), x->leaves);
    return r;
}

/* Sphere k's hit with t > 0 along each lane's ray, in the lanes `asking`, where it is
 * nearer than `best`'s; of equal ones the lower sphere index, whatever order the spheres
 * come in (the all-spheres loop's or a BVH's). */
RC_ALWAYS_INLINE void closest_hit_test(RC_SPHERE_SPACE const rc_sphere* spheres,
                                       __global const rc_sphere_lo* spheres_lo, int k,
                                       const lane_ray* ray, vmask asking, nearest_hit* best)
{
    const uvec3 c_lo = center_lo_of(spheres_lo, k);
    const lane_crossing x = lane_sphere_crossing(&spheres[k], c_lo, k, ray);
    if (!RC_ANY(asking & x.crosses))
        return;
    const lane_roots r = lane_sphere_roots(&spheres[k], &x, asking);
    const vmask use_near = r.near_t > (real_t)0;
    const vreal t = select(r.far_t, r.near_t, use_near);
    const vmask nearer = asking & r.crosses & (t > (real_t)0) &
                         ((t < best->t) | ((t == best->t) & ((vmask)(k) < best->sphere)));
    if (!RC_ANY(nearer))
        return;
    const lvec3 from_center = lvec3_madd(x.from_center, t, ray->dir);
    const uvec3 c = sphere_vec3(spheres[k].center);
    const lvec3 point = {c.x + from_center.x, c.y + from_center.y, c.z + from_center.z};
    best->t = select(best->t, t, nearer);
    best->normal = lvec3_select(
        best->normal, lvec3_scale(from_center, (vreal)((real_t)1 / (real_t)spheres[k].radius)),
        nearer);
    best->point = lvec3_select(best->point, point, nearer);
#if RC_EXTENDED
    /* the point's remainder: the error of c + from_center's rounding (Knuth's two-sum,
     * exact), plus the centre's own */
    const lvec3 point_lo = {sum_error(c.x, from_center.x, point.x) + c_lo.x,
                            sum_error(c.y, from_center.y, point.y) + c_lo.y,
                            sum_error(c.z, from_center.z, point.z) + c_lo.z};
    best->point_lo = lvec3_select(best->point_lo, point_lo, nearer);
#endif
    best->sphere = select(best->sphere, (vmask)(k), nearer);
}

/* A light on a sphere's surface (docs/spec.md, "Shadows and mirrors": "strictly
 * between") puts a root at t_max itself, which rounding moves to either side. A root's
 * absolute error is a few roundings of |o - c| + R (the terms it is formed from), so a
 * root within RC_ENDPOINT_ROUNDINGS of those of t_max counts as the light's own point, not
 * as a blocker. */
#define RC_ENDPOINT_ROUNDINGS 64
#if RC_USE_DOUBLE
#define RC_UNIT_ROUNDOFF DBL_EPSILON
#else
#define RC_UNIT_ROUNDOFF FLT_EPSILON
#endif

/* How far from the light's end a root counts as the light's own point: RC_ENDPOINT_ROUNDINGS
 * roundings of `scale`, |o - c| + R. */
vreal endpoint_margin(vreal scale)
{
    return (real_t)(RC_ENDPOINT_ROUNDINGS * RC_UNIT_ROUNDOFF) * scale;
}

/* Where a root from the receiver counts as the light's own point: past this. */
vreal before_light(vreal t_max, vreal scale)
{
    return t_max - endpoint_margin(scale);
}

/* A shadow ray towards a point light tests a sphere from the light, along -d, in the lanes
 * whose segment is more than RC_FROM_LIGHT_RATIO times as long as the light's distance
 * from the sphere's centre (the receiver then lies at least 16 times farther from it than
 * the light): a root's error grows with the distance from the origin to the centre, and
 * from a far receiver a small sphere near the light is otherwise lost in the endpoint
 * margin (before_light), its shadow with it. Elsewhere either end gives the shadow, and the
 * receiver's keeps the test as cheap as it was: t_max squared is the same for every sphere
 * a query tests. */
#define RC_FROM_LIGHT_RATIO 17

/* Whether sphere k's surface lies at a t in (0, t_max) along each lane's ray, in the lanes
 * `asking` that `blocked` does not hold yet and that do not leave sphere k; adds them to
 * it. The sphere a shadow ray leaves is own_sphere_hides's. Towards a point light a lane far
 * from the sphere tests from the light (RC_FROM_LIGHT_RATIO), unless `near_light` is 0: the
 * caller knows the sphere too far from the light for that (kernels/light_lists.cl), or the
 * ray is not towards a point light. A root within the endpoint margin of the light's end is
 * the light's own point. The margin's square root only where some root lies in (0, t_max):
 * most tests (every one towards a directional light that nothing blocks) have none. */
RC_ALWAYS_INLINE void occlusion_test(RC_SPHERE_SPACE const rc_sphere* spheres,
                                     __global const rc_sphere_lo* spheres_lo, int k,
                                     const lane_ray* ray, vreal t_max, vmask asking,
                                     int near_light, vmask* blocked)
{
    const uvec3 c = sphere_vec3(spheres[k].center);
    const uvec3 c_lo = center_lo_of(spheres_lo, k);
    lvec3 from_center = origin_from_center(ray, c, c_lo);
    lvec3 dir = ray->dir;
    vmask from_light = (vmask)(0);
    if (near_light) {
        uvec3 light = uvec3_sub(ray->light, c);
#if RC_EXTENDED
        light.x += ray->light_lo.x - c_lo.x;
        light.y += ray->light_lo.y - c_lo.y;
        light.z += ray->light_lo.z - c_lo.z;
#endif
        const real_t far = (real_t)(RC_FROM_LIGHT_RATIO * RC_FROM_LIGHT_RATIO) *
                           (light.x * light.x + light.y * light.y + light.z * light.z);
        /* whether some lane's t_max^2 passes far, in one scalar compare (lane_ray) */
        if (ray->longest_squared > far) {
            from_light = t_max * t_max > (vreal)(far);
            from_center = lvec3_select(from_center, lvec3_uniform(light), from_light);
            dir = lvec3_select(dir, lvec3_scale(dir, (vreal)(-1)), from_light);
        }
    }
    const lane_crossing x = crossing_from(&spheres[k], k, from_center, dir, ray->leaving);
    const vmask open = asking & ~*blocked & ~x.leaves;
    if (!RC_ANY(open & x.crosses))
        return;
    const lane_roots r = lane_sphere_roots(&spheres[k], &x, open);
    const vmask near_ahead = (r.near_t > (real_t)0) & (r.near_t < t_max);
    const vmask far_ahead = (r.far_t > (real_t)0) & (r.far_t < t_max);
    const vmask candidate = open & r.crosses & (near_ahead | far_ahead);
    if (!RC_ANY(candidate))
        return;
    const vreal scale = sqrt(lvec3_dot(x.from_center, x.from_center)) + (real_t)spheres[k].radius;
    /* the light's end: t_max from the receiver, 0 from the light */
    const vreal first = select((vreal)(0), endpoint_margin(scale), from_light);
    const vreal last = select(before_light(t_max, scale), t_max, from_light);
    const vmask near_between = (r.near_t > first) & (r.near_t < last);
    const vmask far_between = (r.far_t > first) & (r.far_t < last);
    *blocked |= candidate & (near_between | far_between);
}

/* Whether the sphere a shadow ray leaves hides its light, t_max away, the ray's unit
 * direction l making l.n = `l_dot_n` with the outward normal there: where its other root,
 * -2 R l.n, lies in (0, t_max) short of the endpoint margin (scale 2R, |o - c| + R with
 * o on the sphere). Seen from outside that is where l.n < 0 and the light lies beyond the
 * sphere. No branch, and no test of the sphere's centre: every lane leaves a sphere. */
vmask own_sphere_hides(vreal radius, vreal l_dot_n, vreal t_max)
{
    const vreal other = (real_t)-2 * radius * l_dot_n;
    return (other > (real_t)0) & (other < before_light(t_max, (real_t)2 * radius));
}

#endif
