// The baseline a user would pick for many spheres on a CPU (issue 8): Intel Embree 3.
// Spheres are one RTC_GEOMETRY_TYPE_SPHERE_POINT geometry (float4 x, y, z, r), built with
// RTC_BUILD_QUALITY_HIGH (SAH). Rays go in 16-ray packets of 4x4 pixels (rtcIntersect16,
// coherent flag), packets in parallel over every OpenMP thread; each packet is then Phong
// shaded exactly as spec-notes says (the camera formula, linear colour, literal specular,
// clamp and round to 8 bits) in float, one short SIMD loop per step.
#pragma once

#include "host/image/image.h"
#include "host/scene/scene.h"

#include <embree3/rtcore.h>

#include <vector>

namespace rc::bench {

class EmbreeBaseline {
public:
    // Builds the BVH; throws RuntimeFailure if Embree reports an error.
    explicit EmbreeBaseline(const Scene& scene);
    ~EmbreeBaseline();
    EmbreeBaseline(const EmbreeBaseline&) = delete;
    EmbreeBaseline& operator=(const EmbreeBaseline&) = delete;

    // The wall time of the BVH build (geometry upload and rtcCommitScene).
    double buildMilliseconds() const { return build_ms_; }

    // Renders a width x height frame into `out` (resized as needed), bottom row first.
    void render(int width, int height, Image& out) const;

    struct FlatSphere {
        float cx, cy, cz, inv_r, cr, cg, cb, ka, kd, ks, ksp, ksm;
    };
    struct FlatLight {
        float x, y, z, r, g, b; // directional: the unit vector towards it; point: position
    };
    struct FlatCamera {
        float eye[3], ll[3], ul[3], lr[3], ur[3], ambient[3], background[3];
    };

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    double build_ms_ = 0;
    FlatCamera camera_{};
    std::vector<FlatSphere> spheres_;
    std::vector<FlatLight> directional_;
    std::vector<FlatLight> point_;
};

} // namespace rc::bench
