// The Embree tracer renders what the double reference renders, shadows and reflections
// included: every pixel within 2/255 but for a small share. Embree intersects in float and
// starts secondary rays an epsilon off the surface, so a ray that grazes a silhouette, or
// meets a sphere within that epsilon of where it starts (sphereflake children touch their
// parents), may find another sphere than the reference does; a mirror repeats such pixels.
#include "bench/embree_tracer.h"
#include "bench/raytrace_scenes.h"
#include "near_reference.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

using bench::EmbreeSecondary;

constexpr int kTolerance = 2;             // /255
constexpr double kMaxShareBeyond = 0.002; // of the pixels
constexpr unsigned kClutterSeed = 7;

class EmbreeTracerTest : public testing::TestWithParam<EmbreeSecondary> {};

void expectMatchesReference(const Scene& scene, EmbreeSecondary mode, int width, int height)
{
    const bench::EmbreeTracer embree(scene, mode);
    Image image;
    embree.render(width, height, image);
    test::expectNearReference(image, scene, width, height, kTolerance, kMaxShareBeyond);
}

TEST_P(EmbreeTracerTest, As4WithoutShadowsMatchesReference)
{
    expectMatchesReference(as4Scene(), GetParam(), 128, 128);
}

TEST_P(EmbreeTracerTest, As4ShadowsMatchReference)
{
    expectMatchesReference(scenes::as4Shadows(), GetParam(), 256, 256);
}

TEST_P(EmbreeTracerTest, As4MirrorsMatchReference)
{
    expectMatchesReference(scenes::as4Mirrors(), GetParam(), 256, 256);
}

TEST_P(EmbreeTracerTest, OddSizesMatchReference) // packets straddling the right and top edges
{
    expectMatchesReference(scenes::as4Mirrors(), GetParam(), 1, 1);
    expectMatchesReference(scenes::as4Mirrors(), GetParam(), 17, 13);
}

TEST_P(EmbreeTracerTest, HallOfMirrorsMatchesReference) // sixteen reflections deep
{
    expectMatchesReference(scenes::hallOfMirrors(), GetParam(), 160, 90);
}

TEST_P(EmbreeTracerTest, TracedClutterMatchesReference)
{
    expectMatchesReference(scenes::tracedClutter(200, kClutterSeed, 0.3), GetParam(), 192, 108);
}

TEST_P(EmbreeTracerTest, WhittedSphereflakeMatchesReference)
{
    expectMatchesReference(scenes::whittedSphereflake(2), GetParam(), 128, 128);
}

// Every pixel casts one eye ray; a scene without mirrors no reflected ray; a shadow ray
// per lit hit and shadowing light, so two lights give at most two per pixel.
TEST_P(EmbreeTracerTest, CountsTheRaysItCasts)
{
    constexpr int kSide = 64;
    Image image;
    const bench::EmbreeRayCounts shadows =
        bench::EmbreeTracer(scenes::as4Shadows(), GetParam()).render(kSide, kSide, image);
    EXPECT_EQ(shadows.eye, kSide * kSide);
    EXPECT_EQ(shadows.reflected, 0);
    EXPECT_GT(shadows.shadow, 0);
    EXPECT_LE(shadows.shadow, 2 * kSide * kSide);
    const bench::EmbreeRayCounts mirrors =
        bench::EmbreeTracer(scenes::as4Mirrors(), GetParam()).render(kSide, kSide, image);
    EXPECT_GT(mirrors.reflected, 0);
    EXPECT_LE(mirrors.reflected, scenes::as4Mirrors().max_depth * kSide * kSide);
}

INSTANTIATE_TEST_SUITE_P(Modes, EmbreeTracerTest,
                         testing::Values(EmbreeSecondary::Packets, EmbreeSecondary::SingleRays),
                         [](const testing::TestParamInfo<EmbreeSecondary>& info) {
                             return info.param == EmbreeSecondary::Packets ? "Packets"
                                                                           : "SingleRays";
                         });

} // namespace
} // namespace rc
