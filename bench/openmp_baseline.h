// The CPU baseline the kernel is measured against: the same scene and model as a plain
// C++ loop, float, one `#pragma omp parallel for simd` loop over the pixels, built with
// -O3 -march=native -fopenmp. Written to win, not to lose:
//  - the scene's structure is a compile-time constant (AS4: 3 spheres, 1 directional,
//    1 point light), so the per-pixel loops unroll and GCC vectorises the pixel loop;
//  - the body is branch-free (selects), the highlight uses the same polynomial
//    exp2/log2 as the kernel (libm's are not vectorised without -ffast-math);
//  - the same well-conditioned intersection as the kernel, so the accuracy is equal.
// It handles the AS4 structure only (that is what it is measured on).
#pragma once

#include "host/image/image.h"
#include "host/scene/scene.h"

#include <vector>

namespace rc::bench {

class OpenMpBaseline {
public:
    explicit OpenMpBaseline(const Scene& scene);
    void render(int width, int height, Image& out) const;

    struct FlatSphere {
        float cx, cy, cz, r2, inv_r, cr, cg, cb, ka, kd, ks, ksp, ksm;
    };
    struct FlatLight {
        float x, y, z, r, g, b;
    };
    struct FlatCamera {
        float eye[3], p00[3], pu[3], pv[3], ambient[3];
    };

private:
    FlatCamera camera_{};
    std::vector<FlatSphere> spheres_;
    std::vector<FlatLight> directional_; // unit vector towards the light
    std::vector<FlatLight> point_;       // position
};

} // namespace rc::bench
