// The Embree baseline of shadows and mirror reflections: the same paths as the
// kernels trace (docs/spec.md, "Shadows and mirrors"), with Embree 3's queries. Each 4x4-pixel
// packet starts with rtcIntersect16 (coherent) for its eye rays; then, for as long as any of its
// paths goes on, a shadow ray per lane and light that casts shadows and adds something
// there (rtcOccluded), and a reflected ray per lane whose kr is not zero (rtcIntersect),
// each step shaded in float in one SIMD loop over the lanes as bench/embree_baseline.cpp
// shades. Rays leave a surface from an epsilon: tnear = 128 float roundings of the
// larger of |p| and the sphere's radius, the scale of Embree's own rounding there. Packets run in
// parallel over every OpenMP thread.
#pragma once

#include "bench/embree_spheres.h"
#include "host/image/image.h"
#include "host/scene/scene.h"

namespace rc::bench {

// How the secondary rays (shadow and reflected) go to Embree: as the packet's 16 rays
// (rtcOccluded16, rtcIntersect16) or one at a time (rtcOccluded1, rtcIntersect1), which
// Embree's documentation advises for incoherent rays. Eye rays are always packets.
enum class EmbreeSecondary { Packets, SingleRays };

// The rays one frame cast, by kind.
struct EmbreeRayCounts {
    long eye = 0, shadow = 0, reflected = 0;
};

class EmbreeTracer {
public:
    // Builds the BVH; throws RuntimeFailure if Embree reports an error.
    EmbreeTracer(const Scene& scene, EmbreeSecondary secondary);

    double buildMilliseconds() const { return spheres_.buildMilliseconds(); }

    // Renders a width x height frame into `out` (resized as needed), bottom row first.
    EmbreeRayCounts render(int width, int height, Image& out) const;

private:
    EmbreeSpheres spheres_;
    FlatScene flat_;
    EmbreeSecondary secondary_;
};

} // namespace rc::bench
