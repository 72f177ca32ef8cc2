// One light's share of a lane's Phong colour (docs/spec.md, "Shading"): the Lambert factor and the
// highlight, summed per colour channel into the lanes' diffuse and specular sums. Shared by
// the OpenMP and Embree baselines, whose lane blocks have nx/ny/nz (unit normal), ksp,
// and diff[3]/spec[3] arrays, and whose lights have x/y/z and r/g/b; the Embree tracer
// takes the two factors alone (lightFactors), to mask them by its shadow rays. Inline, so the
// callers' `omp simd` loops stay vector.
#pragma once

#include "bench/highlight_power.h"

#include <algorithm>

namespace rc::bench {

// A light's two factors at a lane: max(l.n, 0) and the highlight max(r.v, 0)^ksp.
struct LightFactors {
    float lambert, spec;
};

// l = (lx, ly, lz): unit, towards the light; v = (vx, vy, vz): unit, towards the eye.
// r = -l + 2 (l.n) n, so r.v = 2 (l.n)(n.v) - l.v and r is never formed.
template <class Lanes>
[[gnu::always_inline]] inline LightFactors lightFactors(float lx, float ly, float lz, float vx,
                                                        float vy, float vz, int l, const Lanes& b)
{
    const float n_dot_v = b.nx[l] * vx + b.ny[l] * vy + b.nz[l] * vz;
    const float l_dot_n = lx * b.nx[l] + ly * b.ny[l] + lz * b.nz[l];
    const float r_dot_v = 2.0f * l_dot_n * n_dot_v - (lx * vx + ly * vy + lz * vz);
    return {std::max(l_dot_n, 0.0f), highlightPower(r_dot_v, b.ksp[l])};
}

template <class Light, class Lanes>
[[gnu::always_inline]] inline void addLightTerms(const Light& light, float lx, float ly, float lz,
                                                 float vx, float vy, float vz, int l, Lanes& b)
{
    const LightFactors f = lightFactors(lx, ly, lz, vx, vy, vz, l, b);
    b.diff[0][l] += f.lambert * light.r;
    b.diff[1][l] += f.lambert * light.g;
    b.diff[2][l] += f.lambert * light.b;
    b.spec[0][l] += f.spec * light.r;
    b.spec[1][l] += f.spec * light.g;
    b.spec[2][l] += f.spec * light.b;
}

} // namespace rc::bench
