// A kernel image against the double-precision scalar reference.
//
// Tolerance: every channel of every pixel within 1/255. The kernel computes in float,
// so a channel whose exact value lies within ~1e-6 of a rounding boundary (k + 0.5)/255
// may round the other way: that is the 1/255. The one allowed exception is a pixel whose
// ray grazes a silhouette so closely that float and double disagree about hit or miss;
// such a pixel is only accepted when the reference itself says it is ambiguous (its
// discriminant is within kGrazingMargin of zero, relative to b^2), at most one pixel in
// a thousand, and the test prints each one.
#pragma once

#include "host/reference/reference.h"
#include "host/scene/scene.h"
#include "image_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace rc::test {

inline constexpr int kReferenceTolerance = 1;
inline constexpr double kGrazingMargin = 1e-5;

// Whether the reference's ray for pixel (i, j) passes within kGrazingMargin of some
// sphere's silhouette, where float and double may disagree about the hit.
inline bool isGrazing(const Scene& scene, int width, int height, int i, int j)
{
    const Vec3 e = scene.camera.eye;
    const Vec3 d = referenceViewportPoint(scene.camera, width, height, i, j) - e;
    for (const Sphere& s : scene.spheres) {
        const Vec3 ec = e - s.center;
        const double b = dot(d, ec);
        const double disc = b * b - dot(d, d) * (dot(ec, ec) - s.radius * s.radius);
        if (std::abs(disc) <= kGrazingMargin * b * b)
            return true;
    }
    return false;
}

inline void expectMatchesReference(const Image& kernel_image, const Scene& scene)
{
    const int width = kernel_image.width, height = kernel_image.height;
    const Image reference = renderReference(scene, width, height);
    const auto cmp = compareImages(kernel_image, reference, kReferenceTolerance);
    int grazing = 0;
    for (const auto& d : cmp.beyond) {
        if (isGrazing(scene, width, height, d.i, d.j)) {
            ++grazing;
            std::cout << "  grazing pixel " << describe(d) << " accepted\n";
            continue;
        }
        ADD_FAILURE() << width << "x" << height << ": pixel " << describe(d);
    }
    EXPECT_LE(grazing, width * height / 1000 + 1) << "too many grazing pixels";
}

} // namespace rc::test
