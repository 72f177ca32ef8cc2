// Secondary rays through the BVH (kernels/bvh.cl) against the all-spheres loop, bit for bit:
// the same image and the same ray counts on seeded random scenes of shadows and mirrors
// (every shadow and reflected ray starts on a sphere's surface), at every lane count, with
// the eye rays tiled and not, in float and fp64 where the device has it. That the BVH's
// scenes match the double reference is kernel_trace_test's (its random scenes take it).
#include "far_cluster_scenes.h"
#include "host/accel/bvh.h"
#include "host/errors.h"
#include "host/opencl/device.h"
#include "host/render/renderer.h"
#include "opencl_test_device.h"
#include "random_scenes.h"
#include "test_lanes.h"
#include "traced_frames.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace rc {
namespace {

constexpr int kWidth = 160, kHeight = 120;

test::TracedFrame renderWith(const cl::Device& device, const Scene& scene, RendererOptions options,
                             SecondaryRays secondary)
{
    options.secondary = secondary;
    options.shadow_lists = ShadowLists::Off; // shadow rays through the BVH too
    Renderer renderer(device, scene, options);
    EXPECT_EQ(renderer.config().bvh, secondary == SecondaryRays::Bvh);
    return test::renderCounted(renderer, kWidth, kHeight);
}

void expectSame(const cl::Device& device, const Scene& scene, const RendererOptions& options,
                const std::string& what)
{
    const auto loop = renderWith(device, scene, options, SecondaryRays::AllSpheres);
    const auto bvh = renderWith(device, scene, options, SecondaryRays::Bvh);
    test::expectSameFrames(bvh, loop, what);
    EXPECT_GT(loop.rays.shadow + loop.rays.reflected, 0u) << what << ": nothing traced";
}

TEST(KernelBvh, SameBytesAsTheAllSpheresLoop)
{
    RC_REQUIRE_DEVICE(device);
    const std::pair<unsigned, TileMode> launches[] = {
        {16, TileMode::Auto}, {4, TileMode::Auto}, {1, TileMode::Auto}, {16, TileMode::Never}};
    // a slow compiler builds a program per scene structure: one seed's largest scene there
    const bool slow = test::compilesSlowly(device);
    const std::vector<unsigned> seeds =
        slow ? std::vector<unsigned>{1} : std::vector<unsigned>{1, 2};
    const std::vector<int> counts = slow ? std::vector<int>{200} : std::vector<int>{8, 40, 200};
    for (unsigned seed : seeds)
        for (int spheres : counts) {
            test::RandomSceneShape shape;
            shape.spheres = spheres;
            const Scene scene = test::randomTracedScene(seed, 5, shape);
            for (const auto& [lanes, tiles] : launches) {
                if (!test::laneCountTested(device, lanes, {16, 4, 1}))
                    continue;
                RendererOptions options;
                options.lanes = lanes;
                options.tiles = tiles;
                expectSame(device, scene, options,
                           "seed " + std::to_string(seed) + ", " + std::to_string(spheres) +
                               " spheres, lanes " + std::to_string(lanes) +
                               (tiles == TileMode::Never ? ", all spheres" : ""));
            }
        }
}

TEST(KernelBvh, SameBytesInFp64)
{
    RC_REQUIRE_DEVICE(device);
    if (!deviceSupportsDouble(device))
        GTEST_SKIP() << "no fp64 on " << device.getInfo<CL_DEVICE_NAME>();
    test::RandomSceneShape shape;
    shape.spheres = 60;
    RendererOptions options;
    options.arithmetic = KernelArithmetic::Double;
    expectSame(device, test::randomTracedScene(3, 16, shape), options, "fp64, depth 16");
}

// A random scene moved 1e5 from 0 on the float-float path (every sphere on it): the rays
// start from float-float positions, and the box tests take the origins' remainders too.
TEST(KernelBvh, SameBytesOnTheExtendedPath)
{
    RC_REQUIRE_DEVICE(device);
    expectSame(device, test::randomSceneMovedFar(3, 5, 60), test::floatFloatForEverySphere(),
               "moved far, float-float");
}

// The eye inside a mirror sphere that holds the others: every box is entered from inside.
TEST(KernelBvh, EyeInsideAMirrorSphere)
{
    RC_REQUIRE_DEVICE(device);
    if (test::compilesSlowly(device))
        GTEST_SKIP() << "a program of its own, for the walk every BVH test runs here";
    test::RandomSceneShape shape;
    shape.spheres = 50;
    shape.eye_inside_one = true;
    expectSame(device, test::randomTracedScene(4, 8, shape), {}, "eye inside");
}

// The BVH's memory: stated for 400,000 spheres, and a scene whose BVH does not fit the
// device's largest allocation refused with what it needs (the program exits 1 on it).
TEST(KernelBvh, ABvhBeyondTheLargestAllocationIsRefused)
{
    RC_REQUIRE_DEVICE(device);
    if (test::compilesSlowly(device))
        GTEST_SKIP() << "a host check, which PoCL's run holds: not worth a slow compiler's build";
    constexpr std::size_t kNodeBytes = sizeof(rc_bvh_node), kIndexBytes = sizeof(std::uint32_t);
    EXPECT_EQ(bvhBytesFor(400000), (2 * 400000 - 1) * kNodeBytes + 400000 * kIndexBytes);
    EXPECT_LT(bvhBytesFor(400000), std::size_t(26) << 20) << "docs: 25.6 MB at 400,000";

    test::RandomSceneShape shape;
    shape.spheres = 300;
    const Scene scene = test::randomTracedScene(8, 2, shape);
    RendererOptions options;
    options.secondary = SecondaryRays::Bvh;
    options.max_allocation = bvhBytesFor(scene.spheres.size()) - 1; // the spheres fit
    try {
        Renderer renderer(device, scene, options);
        ADD_FAILURE() << "a BVH beyond the largest allocation was built";
    } catch (const RuntimeFailure& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the BVH of the scene's 300 spheres needs up to"), std::string::npos)
            << what;
        EXPECT_NE(what.find("MiB, more than this device allocates at once"), std::string::npos)
            << what;
    }
    options.max_allocation = bvhBytesFor(scene.spheres.size());
    Image image;
    Renderer(device, scene, options).render(32, 24, image); // it fits: no refusal
}

} // namespace
} // namespace rc
