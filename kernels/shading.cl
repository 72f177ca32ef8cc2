/* Phong shading exactly as spec-notes has it (linear colour, no gamma):
 *   rho = ka C A + sum_lights [ kd C I max(l.n, 0) + ks S I max(r.v, 0)^ksp ]
 *   S = ksm C + (1 - ksm)(1,1,1),  r = -l + 2 (l.n) n,  v = -d (towards the eye)
 * The specular term is not switched off where l.n <= 0 (the assignment's literal
 * formula). Since r.v = 2 (l.n)(n.v) - l.v, r itself is never formed.
 * Summing the lights first, rho = C (ka A + kd sum I max(l.n,0)) + ks S sum I spec. */

/* The material of the sphere each lane hit; lanes that missed keep zeros. */
typedef struct {
    lvec3 color;
    vreal ka, kd, ks, ksp, ksm;
} lane_material;

/* Fills the lanes `here` with sphere `k`'s material (sphere 1's ksm/ksp come from the
 * kernel's arguments, so a drag needs no upload). */
void take_material(lane_material* m, RC_SPHERE_SPACE const rc_sphere* s, RC_MASK k,
                   real_t first_ksm, real_t first_ksp, vmask here)
{
    const real_t ksm = (k == 0) ? first_ksm : (real_t)s->ksm;
    const real_t ksp = (k == 0) ? first_ksp : (real_t)s->ksp;
    m->color.x = select(m->color.x, (vreal)((real_t)s->color[0]), here);
    m->color.y = select(m->color.y, (vreal)((real_t)s->color[1]), here);
    m->color.z = select(m->color.z, (vreal)((real_t)s->color[2]), here);
    m->ka = select(m->ka, (vreal)((real_t)s->ka), here);
    m->kd = select(m->kd, (vreal)((real_t)s->kd), here);
    m->ks = select(m->ks, (vreal)((real_t)s->ks), here);
    m->ksp = select(m->ksp, (vreal)(ksp), here);
    m->ksm = select(m->ksm, (vreal)(ksm), here);
}

/* One pass per distinct sphere among the lanes' hits (the largest index still pending,
 * a uniform value), so the cost is the number of different spheres a run of pixels sees,
 * not the scene's sphere count. */
lane_material gather_material(RC_SPHERE_SPACE const rc_sphere* spheres, vmask sphere,
                              real_t first_ksm, real_t first_ksp)
{
    lane_material m;
    m.color.x = m.color.y = m.color.z = (vreal)(0);
    m.ka = m.kd = m.ks = m.ksp = m.ksm = (vreal)(0);
    vmask pending = sphere >= (vmask)(0);
    while (RC_ANY(pending)) {
        const RC_MASK k = lanes_max(select((vmask)(-1), sphere, pending));
        const vmask here = sphere == (vmask)(k);
        take_material(&m, &spheres[k], k, first_ksm, first_ksp, here);
        pending &= ~here;
    }
    return m;
}

/* Light arriving at a lane, summed over lights, split into what the diffuse and what
 * the specular term will scale. */
typedef struct {
    lvec3 diffuse;
    lvec3 specular;
} light_sums;

/* One light seen from the hit: unit vector `l` towards it, its colour `I`. */
void add_light(light_sums* sums, lvec3 l, uvec3 intensity, lvec3 n, vreal n_dot_v, lvec3 v,
               vreal ksp)
{
    const vreal l_dot_n = lvec3_dot(l, n);
    const vreal r_dot_v = (real_t)2 * l_dot_n * n_dot_v - lvec3_dot(l, v);
    const vreal lambert = fmax(l_dot_n, (vreal)(0));
    const vreal spec = specular_power(r_dot_v, ksp);
    sums->diffuse.x += lambert * intensity.x;
    sums->diffuse.y += lambert * intensity.y;
    sums->diffuse.z += lambert * intensity.z;
    sums->specular.x += spec * intensity.x;
    sums->specular.y += spec * intensity.y;
    sums->specular.z += spec * intensity.z;
}

/* Linear colour of each lane's hit, before clamping. */
lvec3 shade(__constant const rc_camera* cam, RC_LIGHT_SPACE const rc_light* lights,
            __global const rc_light_lo* lights_lo, const nearest_hit* hit, const lane_material* m,
            lvec3 dir)
{
    const lvec3 n = hit->normal;
    const lvec3 v = {-dir.x, -dir.y, -dir.z};
    const vreal n_dot_v = lvec3_dot(n, v);

    light_sums sums;
    sums.diffuse.x = sums.diffuse.y = sums.diffuse.z = (vreal)(0);
    sums.specular = sums.diffuse;

    for (int k = 0; k < RC_DIRECTIONAL_COUNT; ++k) {
        const lvec3 l = lvec3_uniform(light_vec3(lights[k].vec));
        add_light(&sums, l, light_vec3(lights[k].color), n, n_dot_v, v, m->ksp);
    }
    for (int k = RC_DIRECTIONAL_COUNT; k < RC_DIRECTIONAL_COUNT + RC_POINT_COUNT; ++k) {
        const uvec3 q = light_vec3(lights[k].vec);
        lvec3 to_light = {q.x - hit->point.x, q.y - hit->point.y, q.z - hit->point.z};
#if RC_EXTENDED
        /* A light near a far sphere: the high parts cancel, the remainders are what is left. */
        const uvec3 q_lo = remainder_vec3(lights_lo[k].vec);
        to_light.x += q_lo.x - hit->point_lo.x;
        to_light.y += q_lo.y - hit->point_lo.y;
        to_light.z += q_lo.z - hit->point_lo.z;
#endif
        add_light(&sums, lvec3_normalize(to_light), light_vec3(lights[k].color), n, n_dot_v, v,
                  m->ksp);
    }

    const uvec3 ambient = uvec3_load(cam->ambient);
    const vreal white_share = (real_t)1 - m->ksm;
    lvec3 rho;
    rho.x = m->color.x * (m->ka * ambient.x + m->kd * sums.diffuse.x) +
            m->ks * (m->ksm * m->color.x + white_share) * sums.specular.x;
    rho.y = m->color.y * (m->ka * ambient.y + m->kd * sums.diffuse.y) +
            m->ks * (m->ksm * m->color.y + white_share) * sums.specular.y;
    rho.z = m->color.z * (m->ka * ambient.z + m->kd * sums.diffuse.z) +
            m->ks * (m->ksm * m->color.z + white_share) * sums.specular.z;
    return rho;
}

/* The colour of every lane: its hit shaded, or the background where it hit nothing. Runs
 * of pixels that see only background (most of a sparse scene) skip the shading with one
 * uniform branch per work-item, not per lane, so the code stays vector. */
lvec3 shade_hits(__constant const rc_camera* cam, RC_SPHERE_SPACE const rc_sphere* spheres,
                 RC_LIGHT_SPACE const rc_light* lights, __global const rc_light_lo* lights_lo,
                 const nearest_hit* hit, lvec3 dir, real_t first_ksm, real_t first_ksp)
{
    const lvec3 background = lvec3_uniform(uvec3_load(cam->background));
    const vmask missed = hit->sphere < (vmask)(0);
    if (!RC_ANY(hit->sphere >= (vmask)(0)))
        return background;
    const lane_material m = gather_material(spheres, hit->sphere, first_ksm, first_ksp);
    return lvec3_select(shade(cam, lights, lights_lo, hit, &m, dir), background, missed);
}
