/* Shadow rays towards a point light through its cell lists (host/accel/light_lists.h): a
 * cube map around the light, n cells a side on each of its six faces (n per light), each
 * cell listing the spheres that can meet a segment from the light in a direction of the
 * cell, ascending by their nearest distance from the light. A lane's shadow ray tests the
 * spheres of the cell its direction from the light falls in, with occlusion_test, until
 * the list's next sphere lies farther from the light than the lane's hit: the spheres of
 * the every-sphere loop that can block it are all there, so either way gives the same lanes
 * blocked, bit for bit. A light whose lists the host did not build (its budget,
 * light_lists.h) has n = 0, and its shadow rays take the BVH or the loop.
 * Built only where RC_LIGHT_LISTS. */

#include "ray_queries.cl"

#if RC_LIGHT_LISTS

/* Cell index along one face axis, of n, of face coordinate s in [-1, 1]. */
vmask light_cell_column(vreal s, int n)
{
    const vreal scaled = floor((s + (real_t)1) * ((real_t)0.5 * (real_t)n));
    return clamp(to_vmask(scaled), (vmask)(0), (vmask)(n - 1));
}

/* The cell each lane's direction `d` from the light falls in: the face of its largest
 * component (x before y before z where they are equal; 2 axis + 1 where negative), then
 * the other two components over that one's magnitude, as the host's faceDirection.
 * Inlined, as the sphere and box tests: PoCL's calls take their vectors through memory. */
RC_ALWAYS_INLINE vmask light_cell(lvec3 d, int n)
{
    const vreal ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z);
    const vmask on_x = (ax >= ay) & (ax >= az);
    const vmask on_y = ~on_x & (ay >= az);
    const vreal major = select(select(az, ay, on_y), ax, on_x);
    const vreal u = select(d.x, d.y, on_x);
    const vreal v = select(select(d.y, d.z, on_y), d.z, on_x);
    const vreal sign = select(select(d.z, d.y, on_y), d.x, on_x);
    const vmask face = select(select((vmask)(4), (vmask)(2), on_y), (vmask)(0), on_x) +
                       select((vmask)(0), (vmask)(1), sign < (real_t)0);
    /* a zero direction (a hit at the light) takes cell 0: its segment is empty */
    const vmask empty = major == (real_t)0;
    const vreal scale = select((real_t)1 / major, (vreal)(0), empty);
    const vmask column = light_cell_column(u * scale, n), row = light_cell_column(v * scale, n);
    return (face * n + row) * n + column;
}

/* Point light `point`'s cells a side, 0 where it has no lists. */
int light_cells_of(__global const uint* offsets, int point)
{
    return (int)offsets[RC_LIGHT_HEADER_WORDS * point];
}

/* Tests a cell's entries [j, end) for the lanes `here`, in order, until one lies farther
 * from the light than every such lane's hit; where `near_light`, also until one lies
 * `reach` or farther from it, and returns that one's index (else `end`). */
RC_ALWAYS_INLINE uint test_cell_entries(RC_SPHERE_SPACE const rc_sphere* spheres,
                                        __global const rc_sphere_lo* spheres_lo,
                                        __global const rc_tile_entry* entries, uint j, uint end,
                                        real_t reach, int near_light, const lane_ray* ray,
                                        vreal t_max, vmask here, vmask* blocked)
{
    for (; j < end; ++j) {
        const rc_tile_entry e = entries[j];
        if (near_light && (real_t)e.nearest_t >= reach)
            return j;
        const vmask open = here & ~*blocked & (t_max > (real_t)e.nearest_t);
        if (!RC_ANY(open))
            return end;
        occlusion_test(spheres, spheres_lo, (int)e.sphere, ray, t_max, open, near_light, blocked);
    }
    return end;
}

/* Whether some sphere's surface lies at a t in (0, t_max) along each lane's ray towards
 * point light `point`, whose map has n cells a side (n > 0), in the lanes `asking`;
 * `from_light` is each lane's direction from the light towards its ray's origin. One pass
 * per distinct cell among the lanes. */
vmask light_list_occluded(RC_SPHERE_SPACE const rc_sphere* spheres,
                          __global const rc_sphere_lo* spheres_lo, __global const uint* offsets,
                          __global const rc_tile_entry* entries, int point, int n,
                          const lane_ray* ray, vreal t_max, lvec3 from_light, vmask asking)
{
    __global const uint* light = offsets + offsets[RC_LIGHT_HEADER_WORDS * point + 1];
    const vmask cell = light_cell(from_light, n);
    /* past this from the light, no lane's test of a sphere takes the light's end: below 1/17
     * of the longest segment (RC_FROM_LIGHT_RATIO) with room for rounding, since an entry's
     * nearest_t lies below its sphere's distance from the light (light_lists.h) */
    const real_t light_end_reach = sqrt(ray->longest_squared) * (real_t)(1.0 / 16);
    vmask blocked = (vmask)(0);
    vmask pending = asking != (vmask)(0);
    while (RC_ANY(pending)) {
        const RC_MASK c = lanes_max(select((vmask)(-1), cell, pending));
        const vmask here = pending & (cell == (vmask)(c));
        const uint end = light[c + 1];
        const uint far = test_cell_entries(spheres, spheres_lo, entries, light[c], end,
                                           light_end_reach, 1, ray, t_max, here, &blocked);
        test_cell_entries(spheres, spheres_lo, entries, far, end, 0, 0, ray, t_max, here,
                          &blocked);
        pending &= ~here;
    }
    return blocked;
}

#endif
