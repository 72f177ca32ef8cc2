// The Embree baseline renders what the double reference renders: every pixel within
// 2/255 but for at most 0.1% of them. Embree intersects in float, so a ray that grazes a
// silhouette within float's rounding may hit where the reference misses or the reverse; no
// such pixel is allowed beyond that share.
#include "bench/embree_baseline.h"
#include "bench/scene_generators.h"
#include "near_reference.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

constexpr int kTolerance = 2;             // /255
constexpr double kMaxShareBeyond = 0.001; // of the pixels
constexpr unsigned kClutterSeed = 7;

void expectMatchesReference(const Scene& scene, int width, int height)
{
    const bench::EmbreeBaseline embree(scene);
    Image image;
    embree.render(width, height, image);
    test::expectNearReference(image, scene, width, height, kTolerance, kMaxShareBeyond);
}

TEST(EmbreeBaseline, As4SceneMatchesReference)
{
    expectMatchesReference(as4Scene(), 256, 256);
}

TEST(EmbreeBaseline, OddSizesMatchReference) // packets straddling the right and top edges
{
    expectMatchesReference(as4Scene(), 1, 1);
    expectMatchesReference(as4Scene(), 17, 13);
}

TEST(EmbreeBaseline, FieldMatchesReference)
{
    expectMatchesReference(scenes::sphereField(100), 192, 108);
}

TEST(EmbreeBaseline, ClutterMatchesReference)
{
    expectMatchesReference(scenes::clutter(200, kClutterSeed), 192, 108);
}

TEST(EmbreeBaseline, SphereflakeMatchesReference)
{
    expectMatchesReference(scenes::sphereflake(2), 128, 128);
}

TEST(EmbreeBaseline, ReportsBuildTime)
{
    const bench::EmbreeBaseline embree(scenes::sphereField(1000));
    EXPECT_GT(embree.buildMilliseconds(), 0.0);
}

} // namespace
} // namespace rc
