// The tiled kernel on the benchmark's scenes at small sizes (bench/scene_generators.h): bit
// for bit the all-spheres loop's pixels, and within the reference tolerance of the double
// reference, in the default mode. These are the scenes the tile lists were built for: a
// grid field, a depth stack (the early exit), Haines' sphereflake over a huge ground, and
// clutter (radii from 1e-3 to 3, whose smallest spheres take the extended path).
#include "bench/scene_generators.h"
#include "host/render/renderer.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "reference_agreement.h"

#include <gtest/gtest.h>

#include <functional>

namespace rc {
namespace {

struct NamedScene {
    const char* name;
    std::function<Scene()> make;
};

class TileKernelOnBenchScenes : public ::testing::TestWithParam<NamedScene> {};

// In the default mode: the clutter scene's tiny far spheres take the extended path.
Image render(const cl::Device& device, const Scene& scene, TileMode mode, int w, int h)
{
    RendererOptions options = rendererOptionsFor(
        chooseArithmetic(Precision::Precise, scene, w, h, EditedSphereExponent::AsGiven, device));
    options.tiles = mode;
    Renderer renderer(device, scene, options);
    Image image;
    renderer.render(w, h, image);
    EXPECT_EQ(renderer.tiling().tiled, mode == TileMode::Always);
    return image;
}

TEST_P(TileKernelOnBenchScenes, BitIdenticalToAllSpheresAndMatchesTheReference)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = GetParam().make();
    constexpr int kWidth = 192, kHeight = 108;
    const Image all = render(device, scene, TileMode::Never, kWidth, kHeight);
    const Image tiled = render(device, scene, TileMode::Always, kWidth, kHeight);
    const auto cmp = test::compareImages(all, tiled, 0);
    EXPECT_TRUE(cmp.beyond.empty())
        << cmp.beyond.size() << " pixels differ, first " << test::describe(cmp.beyond.front());
    test::expectMatchesReference(tiled, scene);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, TileKernelOnBenchScenes,
    ::testing::Values(NamedScene{"field_1000", [] { return scenes::sphereField(1000); }},
                      NamedScene{"field_10000", [] { return scenes::sphereField(10000); }},
                      NamedScene{"stack_1000", [] { return scenes::depthStack(1000); }},
                      NamedScene{"sphereflake_3", [] { return scenes::sphereflake(3); }},
                      NamedScene{"clutter_1000", [] { return scenes::clutter(1000, 7); }}),
    [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace rc
