// Shadow rays towards point lights through their cell lists (kernels/light_lists.cl)
// against the every-sphere loop, bit for bit: the same image and the same ray counts on
// seeded random scenes of shadows and mirrors, on the Whitted sphereflake, with a light
// inside a sphere and one on a sphere's surface, with spheres by a light and a far receiver,
// and where a light's lists would pass the budget (it keeps the loop), at 16 lanes and one,
// with the BVH for the other rays too.
#include "bench/raytrace_scenes.h"
#include "far_cluster_scenes.h"
#include "far_receiver_scenes.h"
#include "host/accel/light_lists.h"
#include "host/opencl/device.h"
#include "host/render/renderer.h"
#include "opencl_test_device.h"
#include "random_scenes.h"
#include "test_lanes.h"
#include "traced_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rc {
namespace {

constexpr int kWidth = 160, kHeight = 120;

test::TracedFrame renderWith(const cl::Device& device, const Scene& scene, RendererOptions options,
                             ShadowLists lists, SecondaryRays secondary)
{
    options.shadow_lists = lists;
    options.secondary = secondary;
    Renderer renderer(device, scene, options);
    EXPECT_EQ(renderer.config().light_lists, lists == ShadowLists::On);
    return test::renderCounted(renderer, kWidth, kHeight);
}

void expectSame(const cl::Device& device, const Scene& scene, const std::string& what,
                unsigned lanes = 16, SecondaryRays secondary = SecondaryRays::AllSpheres,
                RendererOptions options = {})
{
    options.lanes = lanes;
    const auto loop =
        renderWith(device, scene, options, ShadowLists::Off, SecondaryRays::AllSpheres);
    const auto lists = renderWith(device, scene, options, ShadowLists::On, secondary);
    test::expectSameFrames(lists, loop, what);
    EXPECT_GT(loop.rays.shadow, 0u) << what << ": no shadow ray";
}

// The scene's point light at `position`.
Scene withPointLightAt(Scene scene, Vec3 position)
{
    for (Light& l : scene.lights)
        if (auto* p = std::get_if<PointLight>(&l))
            p->position = position;
    return scene;
}

TEST(KernelLightLists, SameBytesAsTheAllSpheresLoop)
{
    RC_REQUIRE_DEVICE(device);
    // a slow compiler builds a program per scene structure: the larger scene alone there
    const std::vector<int> counts =
        test::compilesSlowly(device) ? std::vector<int>{200} : std::vector<int>{8, 200};
    for (unsigned lanes : test::lanesToTest(device, {16, 1}))
        for (int spheres : counts) {
            test::RandomSceneShape shape;
            shape.spheres = spheres;
            expectSame(device, test::randomTracedScene(1, 5, shape),
                       std::to_string(spheres) + " spheres, lanes " + std::to_string(lanes), lanes);
        }
}

// A random scene moved 1e5 from 0 on the float-float path (every sphere on it): the shadow
// rays start from float-float positions, and the lights are float-float too.
TEST(KernelLightLists, SameBytesOnTheExtendedPath)
{
    RC_REQUIRE_DEVICE(device);
    expectSame(device, test::randomSceneMovedFar(1, 5, 200), "moved far, float-float", 16,
               SecondaryRays::AllSpheres, test::floatFloatForEverySphere());
}

TEST(KernelLightLists, TheTracedClutterAndTheShadowedField)
{
    RC_REQUIRE_DEVICE(device);
    if (test::compilesSlowly(device))
        GTEST_SKIP() << "the lists' cells at 32 and 64 a side: the same kernel code as the "
                        "random scenes', which a slow compiler runs";
    expectSame(device, scenes::tracedClutter(300, 3, 0.3), "clutter of 300");
    expectSame(device, scenes::shadowedField(2000, true), "field of 2000");
}

TEST(KernelLightLists, TheWhittedSphereflakeWithTheBvh)
{
    RC_REQUIRE_DEVICE(device);
    if (test::compilesSlowly(device))
        GTEST_SKIP() << "three programs for the lists' code the random scenes run here";
    expectSame(device, scenes::whittedSphereflake(2), "sphereflake 2, loop");
    expectSame(device, scenes::whittedSphereflake(2), "sphereflake 2, BVH", 16, SecondaryRays::Bvh);
}

// The light inside a sphere (every cell lists it) and on one's surface (its own point).
TEST(KernelLightLists, LightsInsideAndOnSpheres)
{
    RC_REQUIRE_DEVICE(device);
    test::RandomSceneShape shape;
    shape.spheres = 60;
    const Scene scene = test::randomTracedScene(6, 3, shape);
    const Sphere& s = scene.spheres[7];
    expectSame(device, withPointLightAt(scene, s.center + Vec3{0.3 * s.radius, 0, 0}),
               "inside a sphere");
    expectSame(device, withPointLightAt(scene, s.center + Vec3{0, s.radius, 0}),
               "on a sphere's surface");
}

// Small spheres just by the light shadowing a ground 1e4 away: from there the float ray to
// the light strays from the true segment by far more than the lists' slack near the light,
// and those spheres are tested from the light (kernels/ray_queries.cl, occlusion_test).
TEST(KernelLightLists, FarReceiversOfSpheresByTheLight)
{
    RC_REQUIRE_DEVICE(device);
    constexpr int kSmallSpheres = 24;
    std::vector<test::ByTheLight> small;
    for (int k = 0; k < kSmallSpheres; ++k) { // a spiral of spheres, 0.03 to 0.5 away
        const double angle = 2.4 * k, reach = 0.03 + 0.02 * k, lean = 0.04 * (k % 7);
        small.push_back(
            {{lean * std::cos(angle), lean * std::sin(angle), -reach}, 0.004 + 0.001 * (k % 5)});
    }
    const Scene scene = test::byALightOverAFarGround(small);
    const unsigned lanes = test::compilesSlowly(device) ? test::kSlowCompilerLanes : 16;
    expectSame(device, scene, "spheres by the light, ground 1e4 away", lanes);
    expectSame(device, scene, "spheres by the light, ground 1e4 away, BVH", lanes,
               SecondaryRays::Bvh);
}

// Spheres all around the light fill every cell, past the budget: the light has no lists,
// and its shadow rays take the loop.
TEST(KernelLightLists, ALightPastTheBudgetKeepsTheLoop)
{
    RC_REQUIRE_DEVICE(device);
    if (test::compilesSlowly(device))
        GTEST_SKIP() << "the fallback is the loop every traced test runs on a slow compiler";
    test::RandomSceneShape shape;
    shape.spheres = 40;
    Scene scene = test::randomTracedScene(2, 2, shape);
    Vec3 light{};
    for (const Light& l : scene.lights)
        if (const auto* p = std::get_if<PointLight>(&l))
            light = p->position;
    for (int k = 0; k < 70; ++k) { // shells about the light, wider than the rest
        Sphere shell = scene.spheres[1];
        shell.center = light + Vec3{1e-3 * k, 0, 0};
        shell.radius = 40 + k;
        scene.spheres.push_back(shell);
    }
    ASSERT_EQ(buildLightLists(scene).offsets[0], 0u) << "the light's lists were made";
    expectSame(device, scene, "lights inside every shell");
}

} // namespace
} // namespace rc
