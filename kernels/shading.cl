/* Phong shading exactly as docs/spec.md, "Shading", has it (linear colour, no gamma):
 *   rho = ka C A + sum_lights [ kd C I max(l.n, 0) + ks S I max(r.v, 0)^ksp ]
 *   S = ksm C + (1 - ksm)(1,1,1),  r = -l + 2 (l.n) n,  v = -d (towards the eye)
 * The specular term is not switched off where l.n <= 0 (the assignment's literal
 * formula). Since r.v = 2 (l.n)(n.v) - l.v, r itself is never formed.
 * Summing the lights first, rho = C (ka A + kd sum I max(l.n,0)) + ks S sum I spec. */

#include "intersection.cl"
#include "power.cl"

#define RC_LIGHT_COUNT (RC_DIRECTIONAL_COUNT + RC_POINT_COUNT)

/* The material of the sphere each lane hit; lanes that missed keep zeros. */
typedef struct {
    lvec3 color;
    vreal ka, kd, ks, ksp, ksm;
} lane_material;

lane_material no_material(void)
{
    lane_material m;
    m.color.x = m.color.y = m.color.z = (vreal)(0);
    m.ka = m.kd = m.ks = m.ksp = m.ksm = (vreal)(0);
    return m;
}

/* Fills the lanes `here` with sphere `k`'s material (the edited sphere's ksm/ksp come from the
 * kernel's arguments, so a drag needs no upload). Inlined into a traced path's gather
 * (kernels/trace.cl), where it takes fewer instructions; a call in the plain frame's, which
 * inlined takes more (docs/experiments.md). */
RC_ALWAYS_INLINE void take_material_inline(lane_material* m, RC_SPHERE_SPACE const rc_sphere* s,
                                           RC_MASK k, real_t edited_ksm, real_t edited_ksp,
                                           vmask here)
{
    const real_t ksm = (k == RC_EDITED_SPHERE) ? edited_ksm : (real_t)s->ksm;
    const real_t ksp = (k == RC_EDITED_SPHERE) ? edited_ksp : (real_t)s->ksp;
    m->color.x = select(m->color.x, (vreal)((real_t)s->color[0]), here);
    m->color.y = select(m->color.y, (vreal)((real_t)s->color[1]), here);
    m->color.z = select(m->color.z, (vreal)((real_t)s->color[2]), here);
    m->ka = select(m->ka, (vreal)((real_t)s->ka), here);
    m->kd = select(m->kd, (vreal)((real_t)s->kd), here);
    m->ks = select(m->ks, (vreal)((real_t)s->ks), here);
    m->ksp = select(m->ksp, (vreal)(ksp), here);
    m->ksm = select(m->ksm, (vreal)(ksm), here);
}

void take_material(lane_material* m, RC_SPHERE_SPACE const rc_sphere* s, RC_MASK k,
                   real_t edited_ksm, real_t edited_ksp, vmask here)
{
    take_material_inline(m, s, k, edited_ksm, edited_ksp, here);
}

/* One pass per distinct sphere among the lanes' hits (the largest index still pending,
 * a uniform value), so the cost is the number of different spheres a run of pixels sees,
 * not the scene's sphere count. */
lane_material gather_material(RC_SPHERE_SPACE const rc_sphere* spheres, vmask sphere,
                              real_t edited_ksm, real_t edited_ksp)
{
    lane_material m = no_material();
    vmask pending = sphere >= (vmask)(0);
    while (RC_ANY(pending)) {
        const RC_MASK k = lanes_max(select((vmask)(-1), sphere, pending));
        const vmask here = sphere == (vmask)(k);
        take_material(&m, &spheres[k], k, edited_ksm, edited_ksp, here);
        pending &= ~here;
    }
    return m;
}

/* The edited sphere's material in every lane, the values gather_material gives its lanes. */
lane_material edited_sphere_material(RC_SPHERE_SPACE const rc_sphere* spheres, real_t edited_ksm,
                                    real_t edited_ksp)
{
    lane_material m = no_material();
    take_material(&m, &spheres[RC_EDITED_SPHERE], RC_EDITED_SPHERE, edited_ksm, edited_ksp,
                  (vmask)(-1));
    return m;
}

/* Light arriving at a lane, summed over lights, split into what the diffuse and what
 * the specular term will scale. */
typedef struct {
    lvec3 diffuse;
    lvec3 specular;
} light_sums;

light_sums light_sums_zero(void)
{
    /* each member set on its own. Workaround (rusticl, Mesa 22.3): where `specular` is
     * copied from `diffuse` and `diffuse` then replaced (kernels/drag_terms.cl with no
     * lights), its `specular` comes out NaN */
    light_sums sums;
    sums.diffuse.x = sums.diffuse.y = sums.diffuse.z = (vreal)(0);
    sums.specular.x = sums.specular.y = sums.specular.z = (vreal)(0);
    return sums;
}

/* What the hit surface shows every light: its normal n, v towards the eye, and n.v. */
typedef struct {
    lvec3 n, v;
    vreal n_dot_v;
} surface_view;

surface_view surface_view_of(const nearest_hit* hit, lvec3 dir)
{
    surface_view s;
    s.n = hit->normal;
    s.v.x = -dir.x;
    s.v.y = -dir.y;
    s.v.z = -dir.z;
    s.n_dot_v = lvec3_dot(s.n, s.v);
    return s;
}

/* One light seen from the hit, before the material: max(l.n, 0) and r.v. Neither
 * depends on ksm or ksp, so a drag can keep them (kernels/drag_terms.cl). */
typedef struct {
    vreal lambert;
    vreal r_dot_v;
    vreal l_dot_n;
} light_geometry;

light_geometry light_geometry_of(lvec3 l, const surface_view* s)
{
    light_geometry g;
    const vreal l_dot_n = lvec3_dot(l, s->n);
    g.r_dot_v = (real_t)2 * l_dot_n * s->n_dot_v - lvec3_dot(l, s->v);
    g.lambert = fmax(l_dot_n, (vreal)(0));
    g.l_dot_n = l_dot_n;
    return g;
}

/* The vector from each lane's hit to point light k (k >= RC_DIRECTIONAL_COUNT). */
lvec3 hit_to_point_light(RC_LIGHT_SPACE const rc_light* lights,
                         __global const rc_light_lo* lights_lo, int k, const nearest_hit* hit)
{
    const uvec3 q = light_vec3(lights[k].vec);
    lvec3 to_light = {q.x - hit->point.x, q.y - hit->point.y, q.z - hit->point.z};
#if RC_EXTENDED
    /* A light near a far sphere: the high parts cancel, the remainders are what is left. */
    const uvec3 q_lo = remainder_vec3(lights_lo[k].vec);
    to_light.x += q_lo.x - hit->point_lo.x;
    to_light.y += q_lo.y - hit->point_lo.y;
    to_light.z += q_lo.z - hit->point_lo.z;
#endif
    return to_light;
}

/* The unit vector from each lane's hit towards light k (the directional lights first). */
lvec3 towards_light(RC_LIGHT_SPACE const rc_light* lights, __global const rc_light_lo* lights_lo,
                    int k, const nearest_hit* hit)
{
    if (k < RC_DIRECTIONAL_COUNT)
        return lvec3_uniform(light_vec3(lights[k].vec));
    return lvec3_normalize(hit_to_point_light(lights, lights_lo, k, hit));
}

void add_diffuse(light_sums* sums, vreal lambert, uvec3 intensity)
{
    sums->diffuse.x += lambert * intensity.x;
    sums->diffuse.y += lambert * intensity.y;
    sums->diffuse.z += lambert * intensity.z;
}

/* One light's highlight, its power already taken. */
void add_specular(light_sums* sums, vreal spec, uvec3 intensity)
{
    sums->specular.x += spec * intensity.x;
    sums->specular.y += spec * intensity.y;
    sums->specular.z += spec * intensity.z;
}

/* The linear colour from the material and the summed light. */
lvec3 combine_shading(__constant const rc_camera* cam, const lane_material* m,
                      const light_sums* sums)
{
    const uvec3 ambient = uvec3_load(cam->ambient);
    const vreal white_share = (real_t)1 - m->ksm;
    lvec3 rho;
    rho.x = m->color.x * (m->ka * ambient.x + m->kd * sums->diffuse.x) +
            m->ks * (m->ksm * m->color.x + white_share) * sums->specular.x;
    rho.y = m->color.y * (m->ka * ambient.y + m->kd * sums->diffuse.y) +
            m->ks * (m->ksm * m->color.y + white_share) * sums->specular.y;
    rho.z = m->color.z * (m->ka * ambient.z + m->kd * sums->diffuse.z) +
            m->ks * (m->ksm * m->color.z + white_share) * sums->specular.z;
    return rho;
}

/* Linear colour of each lane's hit, before clamping. Inlined: with AVX-512's shorter
 * highlight (kernels/avx512.cl) PoCL's inliner makes it a call otherwise, which slows the
 * frame (docs/experiments.md). */
RC_ALWAYS_INLINE lvec3 shade(__constant const rc_camera* cam,
                             RC_LIGHT_SPACE const rc_light* lights,
                             __global const rc_light_lo* lights_lo, const nearest_hit* hit,
                             const lane_material* m, lvec3 dir)
{
    const surface_view s = surface_view_of(hit, dir);
    light_sums sums = light_sums_zero();
    for (int k = 0; k < RC_LIGHT_COUNT; ++k) {
        const light_geometry g = light_geometry_of(towards_light(lights, lights_lo, k, hit), &s);
        const uvec3 intensity = light_vec3(lights[k].color);
        add_diffuse(&sums, g.lambert, intensity);
        add_specular(&sums, specular_power(g.r_dot_v, m->ksp), intensity);
    }
    return combine_shading(cam, m, &sums);
}

/* The colour of every lane: its hit shaded, or the background where it hit nothing. Runs
 * of pixels that see only background (most of a sparse scene) skip the shading with one
 * uniform branch per work-item, not per lane, so the code stays vector. Inlined: as a
 * call, PoCL passes the hit through memory and keeps the caller's vectors there. */
RC_ALWAYS_INLINE lvec3 shade_hits(__constant const rc_camera* cam,
                                  RC_SPHERE_SPACE const rc_sphere* spheres,
                                  RC_LIGHT_SPACE const rc_light* lights,
                                  __global const rc_light_lo* lights_lo, const nearest_hit* hit,
                                  lvec3 dir, real_t edited_ksm, real_t edited_ksp)
{
    const lvec3 background = lvec3_uniform(uvec3_load(cam->background));
    const vmask missed = hit->sphere < (vmask)(0);
    if (!RC_ANY(hit->sphere >= (vmask)(0)))
        return background;
    const lane_material m = gather_material(spheres, hit->sphere, edited_ksm, edited_ksp);
    return lvec3_select(shade(cam, lights, lights_lo, hit, &m, dir), background, missed);
}
