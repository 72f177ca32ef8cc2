// The baseline a user would pick for many spheres on a CPU: Intel Embree 3, the
// spheres as bench/embree_spheres.h builds them, eye rays only. Rays go in 16-ray packets of 4x4
// pixels (rtcIntersect16, coherent flag), packets in parallel over every OpenMP thread; each packet
// is then Phong shaded exactly as docs/spec.md says (the camera formula, linear colour, literal
// specular, clamp and round to 8 bits) in float, one short SIMD loop per step.
#pragma once

#include "bench/embree_spheres.h"
#include "host/image/image.h"
#include "host/scene/scene.h"

namespace rc::bench {

class EmbreeBaseline {
public:
    // Builds the BVH; throws RuntimeFailure if Embree reports an error.
    explicit EmbreeBaseline(const Scene& scene);

    // The wall time of the BVH build (geometry upload and rtcCommitScene).
    double buildMilliseconds() const { return spheres_.buildMilliseconds(); }

    // Renders a width x height frame into `out` (resized as needed), bottom row first.
    void render(int width, int height, Image& out) const;

private:
    EmbreeSpheres spheres_;
    FlatScene flat_;
};

} // namespace rc::bench
