/* Shadow rays and mirror reflections (docs/spec.md, "Shadows and mirrors"), built only
 * where a scene asks (RC_TRACE: some light casts shadows or some material reflects;
 * RC_SHADOWS: some light casts shadows; RC_MAX_DEPTH: the most reflections a path takes, 0
 * for shadows alone). A path is a loop, not recursion: each lane carries its ray, the
 * weight its reflections have left (the product of their kr) and its colour so far, and
 * the loop runs while any lane is still reflecting.
 *
 * What a ray meets goes through two queries (kernels/ray_queries.cl), the closest hit and
 * whether a segment is occluded, over every sphere in index order (for shadow rays, the
 * light's casters: host/accel/shadow_casters.h) or, where the program has one (RC_BVH),
 * through the BVH (kernels/bvh.cl); the same hits either way. A shadow ray's own sphere,
 * the one it leaves, is decided apart (own_sphere_hides). */

#include "bvh.cl"
#include "light_lists.cl"
#include "pixels.cl"
#include "traced_drag.cl"

/* What the entry kernels hand a traced frame beyond the scene: the sphere count for the
 * secondary rays' loops (the tile lists serve eye rays only), each sphere's kr, the BVH,
 * the point lights' cell lists, the spheres that can hide each light from another
 * (host/accel/shadow_casters.h), where the rays are counted, if asked, and a drag's memory.
 * Declared in every build, so that the tiled kernels' shared work-item can take it: null
 * where a kernel does not trace. */
typedef struct {
    int sphere_count;
    __global const rc_sphere_lo* spheres_lo; /* the remainders, read with the extended path */
    __global const rc_light_lo* lights_lo;
    __global const RC_REAL* mirrors;
    __global const rc_bvh_node* bvh_nodes; /* host/accel/bvh.h, where RC_BVH */
    __global const uint* bvh_spheres;
    __global const uint* light_offsets; /* host/accel/light_lists.h, where RC_LIGHT_LISTS */
    __global const rc_tile_entry* light_entries;
    __global const uint* caster_offsets; /* where the program has no BVH */
    __global const uint* casters;
    __global uint* ray_counts;
    uint count_rays;
    drag_memory drag;
} trace_inputs;

/* An entry kernel's trace_inputs, from the names of RC_ENTRY_PARAMETERS. */
#define RC_TRACE_INPUTS_OF_ENTRY                                                                   \
    {                                                                                              \
        scene_sphere_count(sphere_count), spheres_lo, lights_lo, mirrors, bvh_nodes,             \
            bvh_spheres, light_offsets, light_entries, caster_offsets, casters, ray_counts,        \
            count_rays,                                                                            \
        {                                                                                          \
            drag_slot_of_item, drag_slots, drag_capacity, drag_next_slot, drag_rect, drag_pass     \
        }                                                                                          \
    }

#if RC_TRACE

/* The secondary rays a work-item cast, by kind, one count per lane until the end
 * (lane_total). */
typedef struct {
    vmask shadow, reflected;
} ray_tally;

uint lane_total(vmask counts)
{
#if RC_LANES == 1
    return (uint)counts;
#else
    /* folded, not stored and summed: a private array stays in memory, and PoCL gives
     * every private in memory an array per work-item of the group (docs/experiments.md) */
    const rc_mask2 c2 = RC_FOLD_TO_2(counts, RC_ADD);
    return (uint)(c2.x + c2.y);
#endif
}

/* The lanes of the work-item from `column0` whose pixels lie in the image. */
vmask lanes_in_image(uint width, uint column0)
{
    return RC_LANE_INDEX < (vmask)((RC_MASK)(width - column0));
}

/* Adds a work-item's tally to the frame's counts (RC_RAY_KIND_* of raycaster_types.h). */
void add_ray_counts(__global uint* counts, const ray_tally* tally)
{
    atomic_add(&counts[RC_RAY_KIND_SHADOW], lane_total(tally->shadow));
    atomic_add(&counts[RC_RAY_KIND_REFLECTED], lane_total(tally->reflected));
}

/* The two queries are calls where they walk the BVH or the lights' lists (inlined at every
 * place a path queries, the walk makes Intel's compiler take far longer per program:
 * docs/experiments.md), and at one lane whichever way they go.
 * Workaround (Intel CPU runtime, opencl-rt 2021.2): at one lane, a query inlined into the
 * path's arithmetic comes out differently from a called one, a few pixels 1/255 apart
 * between the BVH's program and the loop's (KernelBvh); at more lanes the two agree. At more
 * lanes the loop's queries are inlined: as calls, PoCL's as4_mirrors frame and its drag are
 * slower, and its heuristics make occluded() a call once occlusion_test tests from either
 * end (docs/experiments.md). */
#if RC_BVH || RC_LIGHT_LISTS || RC_LANES == 1
#define RC_QUERY RC_NEVER_INLINE
#else
#define RC_QUERY RC_ALWAYS_INLINE
#endif

/* The closest hit with t > 0 of each lane's ray, in the lanes `asking`: through the BVH
 * where the program has one, else testing every sphere in index order. */
RC_QUERY nearest_hit closest_hit(RC_SPHERE_SPACE const rc_sphere* spheres,
                                        const trace_inputs* in, const lane_ray* ray, vmask asking)
{
    nearest_hit best = nearest_hit_none();
#if RC_BVH
    bvh_closest_hit(spheres, in->spheres_lo, in->bvh_nodes, in->bvh_spheres, ray, asking, &best);
#else
    for (int k = 0; k < in->sphere_count; ++k)
        closest_hit_test(spheres, in->spheres_lo, k, ray, asking, &best);
#endif
    return best;
}

/* Shadow ray `ray` towards light k, t_max away, as the sphere tests take it: with its
 * longest_squared where k is a point light (lane_ray). Made by the queries, once they have
 * a sphere to test: the lanes' largest is a dozen instructions, and in the AS4 scene the
 * point light's rays test none (host/accel/shadow_casters.h). */
lane_ray segment_to_light(const lane_ray* ray, int k, vreal t_max)
{
    lane_ray r = *ray;
    if (k >= RC_DIRECTIONAL_COUNT)
        r.longest_squared = shadow_segment_longest(t_max);
    return r;
}

/* Whether a sphere other than the one each lane's ray leaves has its surface at a t in
 * (0, t_max) along the ray towards light k, in the lanes `asking`: through the BVH where
 * the program has one, else testing the spheres that can hide light k from another
 * (host/accel/shadow_casters.h), the others being unable to. Stops once every asking lane
 * is blocked. */
RC_QUERY vmask occluded(RC_SPHERE_SPACE const rc_sphere* spheres, const trace_inputs* in,
                        int light, const lane_ray* ray, vreal t_max, vmask asking)
{
    vmask blocked = (vmask)(0);
#if RC_BVH
    const lane_ray segment = segment_to_light(ray, light, t_max);
    bvh_occluded(spheres, in->spheres_lo, in->bvh_nodes, in->bvh_spheres, &segment, t_max, asking,
                 &blocked);
#else
    const uint begin = in->caster_offsets[light], end = in->caster_offsets[light + 1];
    if (begin == end)
        return blocked;
    const lane_ray segment = segment_to_light(ray, light, t_max);
    const int towards_point = light >= RC_DIRECTIONAL_COUNT;
    for (uint j = begin; j < end; ++j) {
        occlusion_test(spheres, in->spheres_lo, (int)in->casters[j], &segment, t_max, asking,
                       towards_point, &blocked);
        if (!RC_ANY(asking & ~blocked))
            break;
    }
#endif
    return blocked;
}

/* occluded(), for light k: through its cell lists where it is a point light that has them. */
RC_QUERY vmask light_occluded(RC_SPHERE_SPACE const rc_sphere* spheres, const trace_inputs* in,
                              int k, const lane_ray* ray, vreal t_max, vmask asking)
{
#if RC_LIGHT_LISTS
    const int point = k - RC_DIRECTIONAL_COUNT;
    const int n = point >= 0 ? light_cells_of(in->light_offsets, point) : 0;
    if (n != 0) {
        const lvec3 from_light = lvec3_scale(ray->dir, (vreal)(-1));
        const lane_ray segment = segment_to_light(ray, k, t_max);
        return light_list_occluded(spheres, in->spheres_lo, in->light_offsets, in->light_entries,
                                   point, n, &segment, t_max, from_light, asking);
    }
#endif
    return occluded(spheres, in, k, ray, t_max, asking);
}

/* Light k seen from each lane's hit: the unit vector towards it, and how far along it the
 * light is (infinity for a directional light). */
typedef struct {
    lvec3 l;
    vreal distance;
} light_path;

light_path light_path_of(RC_LIGHT_SPACE const rc_light* lights,
                         __global const rc_light_lo* lights_lo, int k, const nearest_hit* hit)
{
    light_path p;
    if (k < RC_DIRECTIONAL_COUNT) {
        p.l = lvec3_uniform(light_vec3(lights[k].vec));
        p.distance = (vreal)(INFINITY);
        return p;
    }
    const lvec3 to_light = hit_to_point_light(lights, lights_lo, k, hit);
    const vreal length2 = lvec3_dot(to_light, to_light);
    const vreal inverse = rsqrt_without_division(length2);
    p.l = lvec3_scale(to_light, inverse);
    p.distance = length2 * inverse;
    return p;
}

/* What a path needs of the sphere each lane hit, zeros where it hit none: its material, its
 * radius (for its shadow rays' own-sphere rule, own_sphere_hides) and its kr. All three in one
 * pass per distinct sphere among the lanes, as gather_material (kernels/shading.cl). */
typedef struct {
    lane_material m;
    vreal radius;
    lvec3 kr;
} lane_surface;

RC_ALWAYS_INLINE lane_surface gather_surface(RC_SPHERE_SPACE const rc_sphere* spheres,
                                             __global const RC_REAL* mirrors, vmask sphere,
                                             real_t edited_ksm, real_t edited_ksp)
{
    lane_surface s;
    s.m = no_material();
    vreal radius = (vreal)(0);
    lvec3 kr = lvec3_filled((real_t)0);
    vmask pending = sphere >= (vmask)(0);
    while (RC_ANY(pending)) {
        const RC_MASK k = lanes_max(select((vmask)(-1), sphere, pending));
        const vmask here = sphere == (vmask)(k);
        take_material_inline(&s.m, &spheres[k], k, edited_ksm, edited_ksp, here);
#if RC_SHADOWS
        radius = select(radius, (vreal)((real_t)spheres[k].radius), here);
#endif
#if RC_MAX_DEPTH > 0
        __global const RC_REAL* sphere_kr = mirrors + RC_MIRROR_REALS * k;
        kr.x = select(kr.x, (vreal)((real_t)sphere_kr[0]), here);
        kr.y = select(kr.y, (vreal)((real_t)sphere_kr[1]), here);
        kr.z = select(kr.z, (vreal)((real_t)sphere_kr[2]), here);
#endif
        pending &= ~here;
    }
    s.radius = radius;
    s.kr = kr;
    return s;
}

/* A ray from each lane's hit along `dir`, leaving its sphere. */
lane_ray ray_leaving(const nearest_hit* hit, lvec3 dir)
{
    lane_ray r;
    r.origin = hit->point;
    r.dir = dir;
    r.leaving = hit->sphere;
    r.light.x = r.light.y = r.light.z = (real_t)0;
    r.longest_squared = (real_t)0;
#if RC_EXTENDED
    r.origin_lo = hit->point_lo;
    r.light_lo = r.light;
#endif
    return r;
}

/* The shadow ray from each lane's hit towards light k, along unit `l`. */
lane_ray shadow_ray_of(const nearest_hit* hit, lvec3 l, RC_LIGHT_SPACE const rc_light* lights,
                       __global const rc_light_lo* lights_lo, int k)
{
    lane_ray r = ray_leaving(hit, l);
    r.light = light_vec3(lights[k].vec);
#if RC_EXTENDED
    r.light_lo = remainder_vec3(lights_lo[k].vec);
#endif
    return r;
}

/* shade() of kernels/shading.cl, with each shadowing light's rays: a light that some
 * sphere hides from a lane adds nothing there. The lanes `every_light` cast a shadow ray
 * to every shadowing light, whether or not it lights them, and where `seen` is not null
 * what they see of each light is kept there (kernels/traced_drag.cl). Inlined: as a call,
 * its pointer arguments keep the hit, the material and the tally in memory, which PoCL
 * makes arrays per work-item of the group, and the frame slower (docs/experiments.md). */
RC_ALWAYS_INLINE lvec3 shade_traced(__constant const rc_camera* cam,
                                    RC_SPHERE_SPACE const rc_sphere* spheres,
                                    const trace_inputs* in, RC_LIGHT_SPACE const rc_light* lights,
                                    const nearest_hit* hit, const lane_material* m,
                                    vreal own_radius, lvec3 dir, vmask shading,
                                    vmask every_light, ray_tally* tally, kept_lights* seen)
{
    const surface_view s = surface_view_of(hit, dir);
    light_sums sums = light_sums_zero();
    for (int k = 0; k < RC_LIGHT_COUNT; ++k) {
        const light_path path = light_path_of(lights, in->lights_lo, k, hit);
        light_geometry g = light_geometry_of(path.l, &s);
        vreal spec = specular_power_inline(g.r_dot_v, m->ksp);
        /* only where the light adds something: a ray per lane that it lights */
        const vmask lit = shading & (every_light | (g.lambert > (real_t)0) | (spec > (real_t)0));
        vmask hidden = (vmask)(0);
#if RC_SHADOWS
        if (lights[k].shadows != (real_t)0 && RC_ANY(lit)) {
            const lane_ray shadow = shadow_ray_of(hit, path.l, lights, in->lights_lo, k);
            hidden = lit & own_sphere_hides(own_radius, g.l_dot_n, path.distance);
            if (RC_ANY(lit & ~hidden))
                hidden |= light_occluded(spheres, in, k, &shadow, path.distance, lit & ~hidden);
            tally->shadow += lanes_set(lit);
        }
#endif
        if (seen) {
            seen->lambert[k] = select(g.lambert, (vreal)(RC_HIDDEN_LAMBERT), hidden);
            seen->highlight[k] = highlight_log2(g.r_dot_v);
        }
        g.lambert = select(g.lambert, (vreal)(0), hidden);
        spec = select(spec, (vreal)(0), hidden);
        const uvec3 intensity = light_vec3(lights[k].color);
        add_diffuse(&sums, g.lambert, intensity);
        add_specular(&sums, spec, intensity);
    }
    return combine_shading(cam, m, &sums);
}

/* The mirror direction of unit `dir` about unit `n`, renormalised: d - 2 (d.n) n. */
lvec3 reflected(lvec3 dir, lvec3 n)
{
    const vreal twice = (real_t)2 * lvec3_dot(dir, n);
    const lvec3 r = {dir.x - twice * n.x, dir.y - twice * n.y, dir.z - twice * n.z};
    return lvec3_normalize(r);
}

/* The linear colour of each lane's path, in two sums: `edited`, what its hits on the
 * edited sphere add, and the rest, returned. A path starts at its eye ray's hit `eye_hit`
 * (along unit `dir`), shaded with shadows, and adds kr times what its reflection shows, to
 * RC_MAX_DEPTH. Only the lanes `in_image` trace. Where `kept` is not null, the edited
 * sphere's hits are kept there (kernels/traced_drag.cl). */
RC_ALWAYS_INLINE lvec3 trace_paths(__constant const rc_camera* cam,
                                   RC_SPHERE_SPACE const rc_sphere* spheres,
                                   RC_LIGHT_SPACE const rc_light* lights, const trace_inputs* in,
                                   const nearest_hit* eye_hit, lvec3 dir, real_t edited_ksm,
                                   real_t edited_ksp, vmask in_image, ray_tally* tally,
                                   lvec3* edited, kept_hits* kept)
{
    __global const RC_REAL* mirrors = in->mirrors;
    const lvec3 background = lvec3_uniform(uvec3_load(cam->background));
    nearest_hit hit = *eye_hit;
    vmask alive = (hit.sphere >= (vmask)(0)) & in_image; /* lanes past the edge cast nothing */
    lvec3 rest = lvec3_select(lvec3_filled((real_t)0), background, hit.sphere < (vmask)(0));
    *edited = lvec3_filled((real_t)0);
    lvec3 weight = lvec3_filled((real_t)1);
    for (int depth = 0;; ++depth) {
        if (!RC_ANY(alive))
            break;
        const vmask shaded_sphere = select((vmask)(-1), hit.sphere, alive);
        const vmask on_edited = alive & (hit.sphere == (vmask)(RC_EDITED_SPHERE));
        const int keeping = kept && RC_ANY(on_edited);
        kept_lights seen;
        const lane_surface surface =
            gather_surface(spheres, mirrors, shaded_sphere, edited_ksm, edited_ksp);
        const lvec3 direct = shade_traced(cam, spheres, in, lights, &hit, &surface.m,
                                          surface.radius, dir, alive,
                                          keeping ? on_edited : (vmask)(0), tally,
                                          keeping ? &seen : 0);
        rest = add_path_share(rest, weight, direct, alive & ~on_edited);
        *edited = add_path_share(*edited, weight, direct, on_edited);
        if (keeping)
            keep_hit(kept, on_edited, weight, &seen);
        if (depth == RC_MAX_DEPTH)
            break;
        const lvec3 kr = surface.kr;
        weight = lvec3_mul(weight, kr);
        alive &= (kr.x != (real_t)0) | (kr.y != (real_t)0) | (kr.z != (real_t)0);
        if (!RC_ANY(alive))
            break;
        const lane_ray mirror = ray_leaving(&hit, reflected(dir, hit.normal));
        const nearest_hit next = closest_hit(spheres, in, &mirror, alive);
        tally->reflected += lanes_set(alive);
        const vmask escaped = alive & (next.sphere < (vmask)(0));
        rest = add_path_share(rest, weight, background, escaped);
        alive &= ~escaped;
        hit = next;
        dir = mirror.dir;
    }
    return rest;
}

/* trace_work_item's work, `record` a constant in each of its two calls, so that the
 * record pass's code is compiled out of every other frame's (it slows them:
 * docs/experiments.md). */
RC_ALWAYS_INLINE void trace_work_item_as(__constant const rc_camera* cam,
                                         RC_SPHERE_SPACE const rc_sphere* spheres,
                                         RC_LIGHT_SPACE const rc_light* lights,
                                         const trace_inputs* in, const nearest_hit* hit, lvec3 dir,
                                         real_t edited_ksm, real_t edited_ksp, uint width,
                                         uint row_pitch, uint column0, uint row, __global uint* out,
                                         const int record)
{
    const vmask in_image = lanes_in_image(width, column0);
    ray_tally tally = {(vmask)(0), (vmask)(0)};
    kept_hits kept;
    if (record)
        kept_hits_none(&kept);
    lvec3 edited;
    const lvec3 rest = trace_paths(cam, spheres, lights, in, hit, dir, edited_ksm, edited_ksp,
                                   in_image, &tally, &edited, record ? &kept : 0);
    store_pixels(path_colour(rest, edited), out);
    if (record)
        keep_work_item(&in->drag, &kept, rest, drag_item_of(column0, row, row_pitch), column0, row);
    if (in->count_rays) /* atomics from every work-item slow the frame (docs/experiments.md),
                           so on request */
        add_ray_counts(in->ray_counts, &tally);
}

/* Traces the work-item's paths from its eye rays' hits `hit`, stores its pixels at `out`,
 * counts its rays where asked, and in a drag's record pass keeps what its reshading needs
 * (kernels/traced_drag.cl). */
RC_ALWAYS_INLINE void trace_work_item(__constant const rc_camera* cam,
                                      RC_SPHERE_SPACE const rc_sphere* spheres,
                                      RC_LIGHT_SPACE const rc_light* lights, const trace_inputs* in,
                                      const nearest_hit* hit, lvec3 dir, real_t edited_ksm,
                                      real_t edited_ksp, uint width, uint row_pitch, uint column0,
                                      uint row, __global uint* out)
{
    if (in->drag.pass == RC_PASS_RECORD)
        trace_work_item_as(cam, spheres, lights, in, hit, dir, edited_ksm, edited_ksp, width,
                           row_pitch, column0, row, out, 1);
    else
        trace_work_item_as(cam, spheres, lights, in, hit, dir, edited_ksm, edited_ksp, width,
                           row_pitch, column0, row, out, 0);
}

#endif
