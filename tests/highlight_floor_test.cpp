// The floor below which the kernels drop a highlight: what it drops, ks S I x^ksp, stays
// under 2^-24 whatever the scene's reflectances and light intensities.
#include "host/render/highlight_floor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rc {
namespace {

TEST(HighlightFloor, As4DropsBelowTwoToTheMinus24)
{
    // ks S at most 0.5, the brightest light 1.39: a product under 1
    EXPECT_EQ(highlightFloorLog2(as4Scene()), kHighlightDroppedLog2);
}

TEST(HighlightFloor, BrightLightsLowerTheFloorByTheirLog2)
{
    Scene scene = as4Scene();
    scene.lights.push_back(DirectionalLight{{0, 0, -1}, {1, 1000, 1}});
    // 0.5 x 1000 = 500 < 2^9
    EXPECT_EQ(highlightFloorLog2(scene), kHighlightDroppedLog2 - 9);
}

TEST(HighlightFloor, ReflectanceAndColourAboveOneCount)
{
    Scene scene = as4Scene();
    scene.spheres[2].material.ks = 2;
    scene.spheres[2].color = {0.5, 3, 0.5}; // S = ksm C + 1 - ksm, up to 3 for ksm = 1
    // 2 x 3 x 1.39 = 8.34 < 2^4
    EXPECT_EQ(highlightFloorLog2(scene), kHighlightDroppedLog2 - 4);
}

TEST(HighlightFloor, AmbientLightsHaveNoHighlight)
{
    Scene scene = as4Scene();
    scene.lights.push_back(AmbientLight{{1e6, 1e6, 1e6}});
    EXPECT_EQ(highlightFloorLog2(scene), kHighlightDroppedLog2);
}

TEST(HighlightFloor, WhatIsDroppedStaysUnderTwoToTheMinus24)
{
    for (double intensity : {0.5, 1.0, 1.39, 7.0, 1e3, 4e38}) {
        Scene scene = as4Scene();
        scene.lights = {PointLight{{0, 0, -14}, {intensity, 0, 0}}};
        const double largest_ks_s = 0.5; // AS4's spheres
        const double dropped = largest_ks_s * intensity * std::exp2(highlightFloorLog2(scene));
        EXPECT_LE(dropped, std::exp2(kHighlightDroppedLog2)) << intensity;
        if (largest_ks_s * intensity > 1) { // else the floor is kHighlightDroppedLog2 itself
            EXPECT_GT(dropped * 2, std::exp2(kHighlightDroppedLog2))
                << intensity << ": the floor is no lower than it needs to be";
        }
    }
}

} // namespace
} // namespace rc
