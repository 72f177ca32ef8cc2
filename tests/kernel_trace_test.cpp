// The kernel's shadows and mirror reflections (kernels/trace.cl) against the double
// reference: the three scenes of bench/raytrace_scenes.h and seeded random ones at
// depths 0, 1, 5 and 16, at every lane count; the hard cases; and that a scene without
// shadows or mirrors builds no tracing code. A traced drag's frames: traced_drag_test.cpp.
//
// Tolerance (docs/spec.md, *Precision*): at most 0.5% of the pixels more than 2/255 off. A
// path crosses several float intersections, and a reflected ray that grazes a silhouette may
// hit in float and miss in double (or the other way): those pixels may be far off, and few.
#include "bench/raytrace_scenes.h"
#include "far_cluster_scenes.h"
#include "far_receiver_scenes.h"
#include "host/errors.h"
#include "host/opencl/device.h"
#include "host/reference/reference.h"
#include "host/render/conditioning.h"
#include "host/render/program_config.h"
#include "host/render/renderer.h"
#include "host/scene/scene_file.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "random_scenes.h"
#include "test_lanes.h"

#include <gtest/gtest.h>

#include <vector>

namespace rc {
namespace {

constexpr int kTracedTolerance = 2;
// how much tracedScenesBeyondFloat shrinks the AS4 mirrors scene before moving it far
constexpr double kFarClusterShrink = 0.01;
constexpr double kMostPixelsOff = 0.005;

void expectTracedMatchesReference(const Image& kernel_image, const Scene& scene,
                                  const std::string& what)
{
    const Image reference = renderReference(scene, kernel_image.width, kernel_image.height);
    const auto cmp = test::compareImages(kernel_image, reference, kTracedTolerance);
    const double pixels = double(kernel_image.width) * kernel_image.height;
    EXPECT_LE(double(cmp.beyond.size()), kMostPixelsOff * pixels)
        << what << ": " << cmp.beyond.size() << " pixels more than 2/255 off, the first "
        << test::describe(cmp.beyond.front());
}

Image renderTraced(const cl::Device& device, const Scene& scene, int width, int height,
                   unsigned lanes = 0, RendererOptions options = {})
{
    options.lanes = lanes;
    Renderer renderer(device, scene, options);
    Image image;
    renderer.render(width, height, image);
    return image;
}

TEST(KernelTrace, TheThreeScenesMatchTheReferenceAtEveryLaneCount)
{
    RC_REQUIRE_DEVICE(device);
    const std::pair<const char*, Scene> named[] = {{"as4_shadows", scenes::as4Shadows()},
                                                   {"as4_mirrors", scenes::as4Mirrors()},
                                                   {"hall_of_mirrors", scenes::hallOfMirrors()}};
    for (const auto& [name, scene] : named)
        for (unsigned lanes : test::lanesToTest(device, {1, 4, 16}))
            expectTracedMatchesReference(renderTraced(device, scene, 256, 192, lanes), scene,
                                         std::string(name) + " lanes " + std::to_string(lanes));
}

TEST(KernelTrace, RandomScenesMatchTheReferenceAtDepths0To16)
{
    RC_REQUIRE_DEVICE(device);
    // a program per scene: a slow compiler builds them at its fastest-building lane count
    const unsigned lanes = test::compilesSlowly(device) ? test::kSlowCompilerLanes : 0;
    for (int depth : {0, 1, 5, 16})
        for (unsigned seed : {1u, 2u, 3u}) {
            const Scene scene = test::randomTracedScene(seed, depth);
            expectTracedMatchesReference(renderTraced(device, scene, 160, 120, lanes), scene,
                                         "seed " + std::to_string(seed) + " depth " +
                                             std::to_string(depth));
        }
}

TEST(KernelTrace, OnlyScenesThatAskForItBuildTracingCode)
{
    RC_REQUIRE_DEVICE(device);
    const auto options = [&](const Scene& s) {
        return buildOptions(configureProgram(s, device, {}));
    };
    EXPECT_EQ(options(as4Scene()).find("RC_TRACE"), std::string::npos);
    EXPECT_NE(options(scenes::as4Shadows()).find("-DRC_TRACE=1 -DRC_MAX_DEPTH=0"),
              std::string::npos);
    EXPECT_NE(options(scenes::as4Mirrors()).find("-DRC_TRACE=1 -DRC_MAX_DEPTH=5"),
              std::string::npos);
    Scene flat = scenes::as4Mirrors();
    flat.max_depth = 0;
    EXPECT_NE(options(flat).find("-DRC_MAX_DEPTH=0"), std::string::npos);
}

// The tile lists find the eye rays' hits, and the same hits give the same paths: the tiled
// and the all-spheres kernels give the same bytes, and count the same rays.
TEST(KernelTrace, TiledAndAllSpheresFramesAreBitIdentical)
{
    RC_REQUIRE_DEVICE(device);
    for (const Scene& scene :
         {scenes::as4Mirrors(), scenes::hallOfMirrors(), test::randomTracedScene(4, 5)})
        for (unsigned lanes : test::lanesToTest(device, {1, 8, 16}))
            for (const auto& [width, height] : {std::pair{333, 77}, {256, 256}}) {
                RendererOptions tiled, every;
                tiled.lanes = every.lanes = lanes;
                tiled.tiles = TileMode::Always;
                every.tiles = TileMode::Never;
                Renderer a(device, scene, tiled), b(device, scene, every);
                a.countRays(true);
                b.countRays(true);
                Image with_lists, without;
                a.render(width, height, with_lists);
                b.render(width, height, without);
                ASSERT_TRUE(a.tiling().tiled);
                const auto cmp = test::compareImages(with_lists, without, 0);
                EXPECT_TRUE(cmp.beyond.empty()) << width << "x" << height << " lanes " << lanes
                                                << ": " << test::describe(cmp.beyond.front());
                EXPECT_EQ(a.rayCounts().eye, b.rayCounts().eye);
                EXPECT_EQ(a.rayCounts().shadow, b.rayCounts().shadow);
                EXPECT_EQ(a.rayCounts().reflected, b.rayCounts().reflected);
            }
}

// The frame's ray counts: one eye ray per pixel; inside a closed mirror every path takes
// exactly max_depth reflections; without mirrors none, and without shadows no shadow ray.
TEST(KernelTrace, RayCountsAreWhatThePathsCast)
{
    RC_REQUIRE_DEVICE(device);
    constexpr int kWidth = 67, kHeight = 45; // not a multiple of any lane count
    Scene inside = scenes::as4Mirrors();
    Sphere around = inside.spheres[0];
    around.center = {0, 0, -2};
    around.radius = 40;
    around.material.kr = {0.5, 0.5, 0.5};
    inside.spheres = {around};
    for (Light& light : inside.lights)
        if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = false;
    for (int depth : {1, 5, 16})
        for (unsigned lanes : test::lanesToTest(device, {1, 16})) {
            inside.max_depth = depth;
            RendererOptions options;
            options.lanes = lanes;
            Renderer renderer(device, inside, options);
            renderer.countRays(true);
            Image image;
            renderer.render(kWidth, kHeight, image);
            const RayCounts rays = renderer.rayCounts();
            const std::uint64_t pixels = std::uint64_t(kWidth) * kHeight;
            EXPECT_EQ(rays.eye, pixels);
            EXPECT_EQ(rays.reflected, pixels * std::uint64_t(depth)) << depth << " " << lanes;
            EXPECT_LE(rays.shadow, pixels * std::uint64_t(depth + 1)); // the directional light
        }
    Renderer shadows(device, scenes::as4Shadows());
    Image image;
    shadows.render(kWidth, kHeight, image);
    EXPECT_EQ(shadows.rayCounts().shadow, 0u); // not asked to count
    shadows.countRays(true);
    shadows.render(kWidth, kHeight, image);
    EXPECT_EQ(shadows.rayCounts().reflected, 0u);
    EXPECT_GT(shadows.rayCounts().shadow, 0u);
    Renderer plain(device, as4Scene());
    plain.countRays(true);
    plain.render(kWidth, kHeight, image);
    EXPECT_EQ(plain.rayCounts().eye, 0u); // it counts nothing: no tracing code
}

// The hard cases of shadows and mirrors (docs/spec.md, *Hard cases*), in the default mode.
TEST(KernelTrace, HardCasesMatchTheReference)
{
    RC_REQUIRE_DEVICE(device);
    std::vector<std::pair<std::string, Scene>> cases;
    for (double scale : {1e4, 1e5}) { // a mirror sphere far away, casting and receiving
        Scene s = scenes::as4Mirrors();
        for (Sphere& sphere : s.spheres) {
            sphere.center = scale * sphere.center;
            sphere.radius *= scale;
        }
        for (Light& light : s.lights)
            if (auto* p = std::get_if<PointLight>(&light))
                p->position = scale * p->position;
        cases.emplace_back("mirrors at " + std::to_string(scale), s);
    }
    { // a tiny sphere shadowing a huge ground
        Scene s = scenes::as4Shadows();
        s.spheres = {s.spheres[2], s.spheres[1]};
        s.spheres[0].center = {0, -1.5, -8};
        s.spheres[0].radius = 1e-3 * 50;
        s.spheres[1].center = {0, -1e5 - 2, -10};
        s.spheres[1].radius = 1e5;
        s.lights.push_back(PointLight{{0, 2, -8}, {1, 1, 1}, true});
        cases.emplace_back("tiny over a huge ground", s);
    }
    // a small sphere just by a point light shadowing a ground 1e4 away: from the ground the
    // sphere lies within the shadow ray's endpoint margin, and is tested from the light
    cases.emplace_back("small by a light over a far ground",
                       test::byALightOverAFarGround({{{0, 0, -0.05}, 0.01}}));
    { // a point light inside a sphere, and one on another's surface
        Scene s = scenes::as4Shadows();
        s.lights.push_back(PointLight{s.spheres[1].center, {1, 1, 1}, true});
        s.lights.push_back(
            PointLight{s.spheres[2].center + Vec3{0, s.spheres[2].radius, 0}, {1, 1, 1}, true});
        cases.emplace_back("lights inside and on spheres", s);
    }
    { // the eye inside a mirror sphere, at depth 16
        Scene s = scenes::as4Mirrors();
        Sphere around = s.spheres[0];
        around.center = {0, 0, -2};
        around.radius = 40;
        around.material.kr = {0.8, 0.8, 0.8};
        s.spheres.push_back(around);
        s.max_depth = 16;
        cases.emplace_back("eye inside a mirror", s);
    }
    { // two mirror spheres touching at one point
        Scene s = scenes::as4Mirrors();
        s.spheres[1].center =
            s.spheres[0].center + Vec3{s.spheres[0].radius + s.spheres[1].radius, 0, 0};
        cases.emplace_back("touching", s);
    }
    for (const auto& [name, scene] : cases)
        expectTracedMatchesReference(renderTraced(device, scene, 192, 144), scene, name);
}

// The oblique far sphere of tests/scenes with mirrors and shadows, and the AS4 mirrors
// scene shrunk 100 times and moved 1e5 from 0 (tests/far_cluster_scenes.h): every sphere is
// beyond float for the eye, and the shadow and reflected rays meet the other spheres.
std::vector<std::pair<std::string, Scene>> tracedScenesBeyondFloat()
{
    Scene oblique = loadSceneFile(std::string(RAYCASTER_SOURCE_DIR) +
                                  "/tests/scenes/far_sphere_1e5_oblique.json")
                        .scene;
    for (Sphere& sphere : oblique.spheres)
        sphere.material.kr = {0.5, 0.5, 0.5};
    for (Light& light : oblique.lights)
        if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = true;
    return {{"far_sphere_1e5_oblique with mirrors", oblique},
            {"as4_mirrors shrunk and moved far",
             test::shrunkAndMovedFar(scenes::as4Mirrors(), kFarClusterShrink)}};
}

constexpr int kBeyondFloatSize = 160;

Image renderChoice(const cl::Device& device, const Scene& scene, const ArithmeticChoice& choice,
                   unsigned lanes = 0)
{
    return renderTraced(device, scene, kBeyondFloatSize, kBeyondFloatSize, lanes,
                        rendererOptionsFor(choice));
}

// Spheres beyond float in a traced scene: the precise mode gives them the extended path
// (fp64 or float-float, as for an untraced scene), where the secondary rays' model holds,
// on a device with fp64 or without, and the shadow and reflected rays start from float-float
// positions. Without those positions (the origins' remainders dropped) the cluster has 0.7%
// of its pixels more than 2/255 off.
TEST(KernelTrace, SpheresBeyondFloatTakeTheExtendedPath)
{
    RC_REQUIRE_DEVICE(device);
    for (const auto& [name, scene] : tracedScenesBeyondFloat()) {
        const ArithmeticChoice choice =
            chooseArithmetic(Precision::Precise, scene, kBeyondFloatSize, kBeyondFloatSize,
                             EditedSphereExponent::AsGiven, device);
        EXPECT_EQ(choice.arithmetic, KernelArithmetic::Float) << name << ": " << choice.note;
        EXPECT_NE(choice.extended, ExtendedPath::None) << name << ": " << choice.note;
        EXPECT_NE(choice.note.find("float-float positions"), std::string::npos) << choice.note;
        expectTracedMatchesReference(renderChoice(device, scene, choice), scene, name);
    }
}

// --precision float-float, every sphere on the float-float path, on every device, at a
// vector width and at the scalar work-items a GPU runs.
TEST(KernelTrace, SpheresBeyondFloatTraceInFloatFloat)
{
    RC_REQUIRE_DEVICE(device);
    for (const auto& [name, scene] : tracedScenesBeyondFloat()) {
        const ArithmeticChoice choice =
            chooseArithmetic(Precision::FloatFloat, scene, kBeyondFloatSize, kBeyondFloatSize,
                             EditedSphereExponent::AsGiven, device);
        ASSERT_EQ(choice.extended, ExtendedPath::FloatFloat);
        for (unsigned lanes : test::lanesToTest(device, {16, 1}))
            expectTracedMatchesReference(renderChoice(device, scene, choice, lanes), scene,
                                         name + ", float-float, lanes " + std::to_string(lanes));
    }
}

// Where a sphere is small against the scene's extent (a ground of radius 1e5 under the far
// cluster), float from float-float origins is not enough for its shadows and reflections:
// fp64 throughout where the device has it, else float-float with a warning.
TEST(KernelTrace, WhereSecondaryRaysNeedMoreItIsFp64)
{
    RC_REQUIRE_DEVICE(device);
    Scene scene = test::shrunkAndMovedFar(scenes::as4Mirrors(), kFarClusterShrink);
    Sphere ground = scene.spheres.front();
    ground.radius = 1e5;
    ground.center = scene.spheres.front().center - Vec3{0, ground.radius + 1, 0};
    scene.spheres.push_back(ground);
    const SecondaryConditioning secondary =
        assessSecondaryConditioning(scene, EditedSphereExponent::AsGiven);
    EXPECT_TRUE(secondary.beyond_float);
    EXPECT_LT(secondary.worst_sphere, 3u); // one of the cluster's, not the ground
    const ArithmeticChoice choice =
        chooseArithmetic(Precision::Precise, scene, kBeyondFloatSize, kBeyondFloatSize,
                         EditedSphereExponent::AsGiven, device);
    if (!deviceSupportsDouble(device)) {
        EXPECT_EQ(choice.extended, ExtendedPath::FloatFloat);
        EXPECT_NE(choice.note.find("warning"), std::string::npos) << choice.note;
        return;
    }
    EXPECT_EQ(choice.arithmetic, KernelArithmetic::Double) << choice.note;
    EXPECT_NE(choice.note.find("shadow and reflected rays"), std::string::npos) << choice.note;
    expectTracedMatchesReference(renderChoice(device, scene, choice), scene, "over a far ground");
}

} // namespace
} // namespace rc
