// The spheres that can hide a light from a point of another sphere, per light: what the
// all-spheres loop's shadow rays test (kernels/trace.cl, occluded). The sphere a shadow ray
// leaves is not among them; its own rule decides it (kernels/ray_queries.cl,
// own_sphere_hides). A point on sphere i can lose light k to sphere j only where j meets
// the hull of sphere i and the light (for a point light, the balls of radius (1 - s) r_i
// along the segment from c_i to the light; for a directional light, sphere i swept towards
// it). So a sphere j within r_j of that hull (widened for the kernel's rounding), for some
// other sphere i, is listed, and the loop over the lists gives the every-sphere loop's
// answer, bit for bit. Camera-independent, built once per scene.
#pragma once

#include "host/scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rc {

struct ShadowCasters {
    // Per light in the kernel's order (the directional lights, then the point lights, each
    // in the scene's order), light k's spheres being spheres[offsets[k] .. offsets[k + 1]),
    // ascending. A light without shadows lists none.
    std::vector<std::uint32_t> offsets;
    std::vector<std::uint32_t> spheres;
};

// Beyond this many spheres the pairs are not tested (their count grows as the square):
// every shadowing light lists every sphere.
inline constexpr std::size_t kMostCasterTestSpheres = 512;

ShadowCasters findShadowCasters(const Scene& scene);

} // namespace rc
