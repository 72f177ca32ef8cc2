// A traced frame with the rays it cast, and the check that two ways of tracing it agree bit
// for bit: the same bytes and the same ray counts (kernel_bvh_test, kernel_light_lists_test).
#pragma once

#include "host/render/renderer.h"
#include "image_compare.h"

#include <gtest/gtest.h>

#include <string>

namespace rc::test {

struct TracedFrame {
    Image image;
    RayCounts rays;
};

inline TracedFrame renderCounted(Renderer& renderer, int width, int height)
{
    renderer.countRays(true);
    TracedFrame f;
    renderer.render(width, height, f.image);
    f.rays = renderer.rayCounts();
    return f;
}

inline void expectSameFrames(const TracedFrame& a, const TracedFrame& b, const std::string& what)
{
    const auto cmp = compareImages(a.image, b.image, 0);
    EXPECT_TRUE(cmp.beyond.empty()) << what << ": " << cmp.beyond.size()
                                    << " pixels differ, the first " << describe(cmp.beyond.front());
    EXPECT_EQ(a.rays.eye, b.rays.eye) << what;
    EXPECT_EQ(a.rays.shadow, b.rays.shadow) << what;
    EXPECT_EQ(a.rays.reflected, b.rays.reflected) << what;
}

} // namespace rc::test
