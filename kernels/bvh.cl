/* The secondary rays' BVH (host/accel/bvh.h), walked by a work-item's lanes together: a
 * node is entered where any asking lane's ray meets its box before what that lane has found
 * (closest hit) or before the light (occlusion), and its leaf's spheres are tested with the
 * same per-sphere tests as the all-spheres loop (kernels/trace.cl), so either way gives the
 * same hits, bit for bit: a sphere a ray can hit lies inside its leaf's box and every box
 * above, which the ray therefore meets, and the closest-hit test breaks ties by index.
 * Children are entered in an order chosen by the way the packet's rays run along the node's
 * axis; a short stack holds the others still to visit, RC_BVH_STACK deep (the deepest tree
 * the builder makes). Built only where RC_BVH. */

#include "ray_queries.cl"

#if RC_BVH

/* A box test's slack, relative to the parameter where the ray leaves the box: far beyond
 * the rounding of the slab arithmetic, so a ray that meets a sphere inside the box is never
 * found to miss it (a wider box only costs a few more tests). */
#define RC_BOX_SLACK ((real_t)1e-5)

/* Plain minimum and maximum, one instruction each on a CPU (fmin and fmax must take the
 * number where the other is NaN, three): the slab parameters below are never NaN. */
vreal lane_min(vreal a, vreal b)
{
    return select(b, a, a < b);
}

vreal lane_max(vreal a, vreal b)
{
    return select(b, a, a > b);
}

/* A box plane's offset `plane` - o along one axis, from the origin's high part `o` and,
 * with the extended path, its remainder `o_lo`: then near a far origin the offset is
 * within float's rounding of its own size, as the sphere tests' o - c is, and the slack
 * covers it. */
#if RC_EXTENDED
#define RC_PLANE_OFFSET(plane, o, o_lo) (((real_t)(plane) - (o)) - (o_lo))
#else
#define RC_PLANE_OFFSET(plane, o, o_lo) ((real_t)(plane) - (o))
#endif

/* Whether each lane's ray, from `origin` (and its remainder `origin_lo` with the extended
 * path) with reciprocal direction `inverse` (lane_inverse), meets the box of `node` at a t
 * in [0, t_max]. Inlined: as PoCL's call it took its vectors through memory, and the walk
 * was slower (docs/experiments.md). */
RC_ALWAYS_INLINE vmask lane_box_meets(__global const rc_bvh_node* node, const lane_ray* ray,
                                      lvec3 inverse, vreal t_max)
{
    const lvec3 o = ray->origin;
#if RC_EXTENDED
    const lvec3 o_lo = ray->origin_lo;
#endif
    const vreal tx0 = RC_PLANE_OFFSET(node->lo[0], o.x, o_lo.x) * inverse.x;
    const vreal tx1 = RC_PLANE_OFFSET(node->hi[0], o.x, o_lo.x) * inverse.x;
    const vreal ty0 = RC_PLANE_OFFSET(node->lo[1], o.y, o_lo.y) * inverse.y;
    const vreal ty1 = RC_PLANE_OFFSET(node->hi[1], o.y, o_lo.y) * inverse.y;
    const vreal tz0 = RC_PLANE_OFFSET(node->lo[2], o.z, o_lo.z) * inverse.z;
    const vreal tz1 = RC_PLANE_OFFSET(node->hi[2], o.z, o_lo.z) * inverse.z;
    const vreal enter = lane_max(lane_max(lane_min(tx0, tx1), lane_min(ty0, ty1)),
                                 lane_max(lane_min(tz0, tz1), (vreal)(0)));
    const vreal leave = lane_min(lane_min(lane_max(tx0, tx1), lane_max(ty0, ty1)),
                                 lane_min(lane_max(tz0, tz1), t_max));
    return enter <= leave + RC_BOX_SLACK * fabs(leave);
}

/* A large finite number: a zero direction component's reciprocal. */
#define RC_FLAT_RECIPROCAL ((real_t)1e30)

/* The componentwise reciprocal of each lane's direction, a zero component's made
 * RC_FLAT_RECIPROCAL of its sign: then no slab parameter is 0 x infinity (NaN) where an
 * origin lies on a slab's plane, and a parallel ray's slab limits nothing unless the origin
 * lies outside it, as with the infinite reciprocal. */
lvec3 lane_inverse(lvec3 d)
{
    const vreal flat = (vreal)(RC_FLAT_RECIPROCAL);
    const lvec3 r = {select((real_t)1 / d.x, copysign(flat, d.x), d.x == (real_t)0),
                     select((real_t)1 / d.y, copysign(flat, d.y), d.y == (real_t)0),
                     select((real_t)1 / d.z, copysign(flat, d.z), d.z == (real_t)0)};
    return r;
}

/* Whether the asking lanes' direction components `d` along one axis sum to less than 0. */
int lanes_run_negative(vreal d, vmask asking)
{
    return lanes_sum(select((vreal)(0), d, asking)) < (real_t)0;
}

/* A bit an axis, set where the asking lanes' rays run on the whole towards that axis's
 * minus side: there a node's right child, the upper, is the nearer. Decided once a walk:
 * shadow rays share an end and reflected rays stay close for a while, so the packet
 * mostly agrees. */
uint negative_axes(const lane_ray* ray, vmask asking)
{
    return (uint)lanes_run_negative(ray->dir.x, asking) |
           (uint)lanes_run_negative(ray->dir.y, asking) << 1 |
           (uint)lanes_run_negative(ray->dir.z, asking) << 2;
}

/* The walk of both queries: with `blocked` null, closest_hit_test for every sphere whose
 * box some asking lane meets before its best hit; else occlusion_test for every sphere
 * whose box some lane still unblocked meets before t_max, ending once every asking lane is
 * blocked. Each query calls it with a constant null, so each compiles to its own walk.
 * The queries that call it are calls themselves (RC_QUERY, kernels/trace.cl). */
RC_ALWAYS_INLINE void bvh_walk(RC_SPHERE_SPACE const rc_sphere* spheres,
                               __global const rc_sphere_lo* spheres_lo,
                               __global const rc_bvh_node* nodes, __global const uint* order,
                               const lane_ray* ray, vmask asking, vreal t_max, nearest_hit* best,
                               vmask* blocked)
{
    const lvec3 inverse = lane_inverse(ray->dir);
    /* closest hit: the nearer child first, so that its hit culls the farther; occlusion:
     * the child towards the light first, which finds the blockers of the Whitted scenes
     * sooner than either the nearer or the left child first (docs/experiments.md) */
    const uint negative = negative_axes(ray, asking);
    const uint upper_first = blocked ? ~negative : negative;
    uint stack[RC_BVH_STACK];
    int top = 0;
    uint at = 0;
    for (;;) {
        __global const rc_bvh_node* node = &nodes[at];
        const vmask open = blocked ? asking & ~*blocked : asking;
        if (RC_ANY(open & lane_box_meets(node, ray, inverse, blocked ? t_max : best->t))) {
            if (node->count == 0u) { /* the left child is the next node */
                const int upper = (upper_first >> node->axis) & 1u;
                stack[top++] = upper ? at + 1u : node->first;
                at = upper ? node->first : at + 1u;
                continue;
            }
            for (uint j = node->first; j < node->first + node->count; ++j) {
                if (blocked)
                    occlusion_test(spheres, spheres_lo, (int)order[j], ray, t_max, asking,
                                   ray->longest_squared > (real_t)0, blocked);
                else
                    closest_hit_test(spheres, spheres_lo, (int)order[j], ray, asking, best);
            }
            if (blocked && !RC_ANY(asking & ~*blocked))
                return;
        }
        if (top == 0)
            return;
        at = stack[--top];
    }
}

void bvh_closest_hit(RC_SPHERE_SPACE const rc_sphere* spheres,
                     __global const rc_sphere_lo* spheres_lo, __global const rc_bvh_node* nodes,
                     __global const uint* order, const lane_ray* ray, vmask asking,
                     nearest_hit* best)
{
    bvh_walk(spheres, spheres_lo, nodes, order, ray, asking, best->t, best, 0);
}

void bvh_occluded(RC_SPHERE_SPACE const rc_sphere* spheres,
                  __global const rc_sphere_lo* spheres_lo, __global const rc_bvh_node* nodes,
                  __global const uint* order, const lane_ray* ray, vreal t_max, vmask asking,
                  vmask* blocked)
{
    bvh_walk(spheres, spheres_lo, nodes, order, ray, asking, t_max, 0, blocked);
}

#endif
