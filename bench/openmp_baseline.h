// The CPU baseline the kernel is measured against: the same scene and model as a plain
// C++ loop, float, one `#pragma omp parallel for simd` loop over the pixels, built with
// -O3 -march=native -fopenmp. Written to be good, not to lose: the scene is flattened
// into arrays once, the per-pixel work is branch-light so the compiler vectorises it.
#pragma once

#include "host/image.h"
#include "host/scene.h"

#include <vector>

namespace rc::bench {

class OpenMpBaseline {
public:
    explicit OpenMpBaseline(const Scene& scene);
    void render(int width, int height, Image& out) const;

private:
    struct FlatSphere {
        float cx, cy, cz, r2, inv_r, cr, cg, cb, ka, kd, ks, ksp, ksm;
    };
    struct FlatLight {
        float x, y, z, r, g, b;
    };
    float eye_[3], p00_[3], pu_[3], pv_[3], ambient_[3];
    std::vector<FlatSphere> spheres_;
    std::vector<FlatLight> directional_; // unit vector towards the light
    std::vector<FlatLight> point_;       // position
};

} // namespace rc::bench
