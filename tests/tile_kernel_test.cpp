// The tiled kernel against the all-spheres loop, bit for bit, and against the double
// reference. Walking a tile's list front to back with "nearest, then lowest index" must
// give exactly the pixels of testing every sphere in index order, for every lane count,
// every arithmetic (with the extended paths), every hard-case scene and random scenes of hundreds of spheres with
// bilinear viewports and eyes inside spheres.
#include "covering_scenes.h"
#include "host/errors.h"
#include "host/render/renderer.h"
#include "host/scene/scene_file.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "random_scenes.h"
#include "reference_agreement.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace rc {
namespace {

struct KernelSetup {
    KernelArithmetic arithmetic = KernelArithmetic::Float;
    unsigned lanes = 0;
    TileSize tile = kDefaultTileSize;
    ExtendedPath extended = ExtendedPath::None;
    ExtendedSpheres extended_spheres = ExtendedSpheres::BeyondFloat;
};

Image renderWith(const cl::Device& device, const Scene& scene, int w, int h, const KernelSetup& s,
                 TileMode mode)
{
    RendererOptions options{s.arithmetic, s.lanes, mode, s.tile};
    options.extended = s.extended;
    options.extended_spheres = s.extended_spheres;
    Renderer renderer(device, scene, options);
    Image image;
    renderer.render(w, h, image);
    EXPECT_EQ(renderer.tiling().tiled, mode == TileMode::Always);
    return image;
}

// Returns the tiled image after checking it against the all-spheres one.
Image expectBitIdentical(const cl::Device& device, const Scene& scene, int w, int h,
                         const KernelSetup& s = {})
{
    const Image all = renderWith(device, scene, w, h, s, TileMode::Never);
    const Image tiled = renderWith(device, scene, w, h, s, TileMode::Always);
    const auto cmp = test::compareImages(all, tiled, 0);
    EXPECT_TRUE(cmp.beyond.empty())
        << cmp.beyond.size() << " pixels differ, first " << test::describe(cmp.beyond.front());
    return tiled;
}

bool hasDouble(const cl::Device& device)
{
    return deviceSupportsDouble(device);
}

TEST(TileKernel, As4IsBitIdenticalAtEverySizeLaneCountAndArithmetic)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = as4Scene();
    for (const auto& [w, h] : {std::pair{1, 1}, std::pair{17, 13}, std::pair{512, 512},
                               std::pair{1920, 1080}, std::pair{333, 77}, std::pair{16384, 2}})
        for (const unsigned lanes : {1u, 4u, 16u}) {
            SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " lanes " +
                         std::to_string(lanes));
            expectBitIdentical(device, scene, w, h, {KernelArithmetic::Float, lanes});
        }
    expectBitIdentical(device, scene, 640, 480, {KernelArithmetic::FastFloat, 0});
    if (hasDouble(device))
        expectBitIdentical(device, scene, 640, 480, {KernelArithmetic::Double, 0});
}

TEST(TileKernel, EveryHardCaseSceneIsBitIdentical)
{
    RC_REQUIRE_DEVICE(device);
    const std::filesystem::path folder = RAYCASTER_SOURCE_DIR "/tests/scenes";
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().extension() != ".json")
            continue;
        const SceneFile f = loadSceneFile(entry.path());
        const int w = f.width.value_or(kAs4ImageSize), h = f.height.value_or(kAs4ImageSize);
        SCOPED_TRACE(entry.path().filename().string());
        expectBitIdentical(device, f.scene, w, h, {KernelArithmetic::Float, 0});
        expectBitIdentical(device, f.scene, w, h, {KernelArithmetic::FastFloat, 0});
        // the extended path: float-float for every sphere, and fp64 for those beyond float
        expectBitIdentical(device, f.scene, w, h,
                           {KernelArithmetic::Float, 0, kDefaultTileSize,
                            ExtendedPath::FloatFloat, ExtendedSpheres::Every});
        if (hasDouble(device)) {
            expectBitIdentical(device, f.scene, w, h, {KernelArithmetic::Double, 0});
            expectBitIdentical(device, f.scene, w, h,
                               {KernelArithmetic::Float, 0, kDefaultTileSize, ExtendedPath::Fp64,
                                ExtendedSpheres::BeyondFloat});
        }
        ++scenes;
    }
    EXPECT_GE(scenes, 11);
}

TEST(TileKernel, RandomManySphereScenesAreBitIdenticalAndMatchTheReference)
{
    RC_REQUIRE_DEVICE(device);
    constexpr unsigned kScenes = 8;
    for (unsigned seed = 1; seed <= kScenes; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        test::RandomSceneShape shape;
        shape.spheres = 300;
        shape.eye_inside_one = seed % 2 == 0;
        shape.bilinear_viewport = seed % 4 != 1;
        const Scene scene = test::randomManySphereScene(seed, shape);
        // every third scene puts all its spheres on the float-float path
        const KernelSetup setup{KernelArithmetic::Float, seed % 3 == 0 ? 1u : 0u,
                                seed % 2 ? TileSize{16, 16} : TileSize{32, 8},
                                seed % 3 == 1 ? ExtendedPath::FloatFloat : ExtendedPath::None,
                                ExtendedSpheres::Every};
        const Image tiled = expectBitIdentical(device, scene, 160, 96, setup);
        test::expectMatchesReference(tiled, scene);
    }
}

// A scene whose spheres do not fit a (simulated) small constant memory goes to __global
// memory and renders the same.
TEST(TileKernel, SceneBeyondConstantMemoryRendersFromGlobalMemory)
{
    RC_REQUIRE_DEVICE(device);
    test::RandomSceneShape shape;
    shape.spheres = 120;
    const Scene scene = test::randomManySphereScene(77, shape);
    RendererOptions small;
    small.constant_memory_limit = 1024; // the camera and lights fit, 120 spheres do not
    Renderer in_global(device, scene, small);
    EXPECT_FALSE(in_global.config().spheres_in_constant);
    EXPECT_TRUE(in_global.config().lights_in_constant);
    Renderer in_constant(device, scene);
    EXPECT_TRUE(in_constant.config().spheres_in_constant);
    Image a, b;
    in_global.render(96, 64, a);
    in_constant.render(96, 64, b);
    EXPECT_TRUE(test::compareImages(a, b, 0).beyond.empty());
    test::expectMatchesReference(a, scene);
}

TEST(TileKernel, ListsThatDoNotFitAreRefusedOrLeftToTheAllSpheresLoop)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = as4Scene();
    RendererOptions tight;
    tight.max_tile_entries = 10;
    tight.tiles = TileMode::Always;
    Image image;
    EXPECT_THROW(Renderer(device, scene, tight).render(512, 512, image), RuntimeFailure);
    tight.tiles = TileMode::Auto;
    Renderer fallback(device, scene, tight);
    fallback.render(512, 512, image);
    EXPECT_FALSE(fallback.tiling().tiled);
    test::expectMatchesReference(image, scene);
}

// Tiles that see nothing hold the background colour exactly, and a camera change makes
// new lists.
TEST(TileKernel, EmptyTilesShowTheBackgroundAndNewCamerasGetNewLists)
{
    RC_REQUIRE_DEVICE(device);
    Scene scene = as4Scene();
    scene.background = {0.2, 0.6, 1.0};
    RendererOptions options;
    options.tiles = TileMode::Always;
    Renderer renderer(device, scene, options);
    Image image;
    renderer.render(128, 128, image);
    EXPECT_GT(renderer.tiling().tiles, 0u);
    const std::uint8_t* corner = image.pixel(127, 127); // top right: no sphere there
    EXPECT_EQ(int(corner[0]), 51);
    EXPECT_EQ(int(corner[1]), 153);
    EXPECT_EQ(int(corner[2]), 255);
    test::expectMatchesReference(image, scene);

    Camera moved = scene.camera;
    const Vec3 shift{0.8, -0.5, 0};
    for (Vec3* p :
         {&moved.eye, &moved.lower_left, &moved.lower_right, &moved.upper_left, &moved.upper_right})
        *p = *p + shift;
    renderer.setCamera(moved);
    renderer.render(128, 128, image);
    scene.camera = moved;
    test::expectMatchesReference(image, scene);
}

// The cost rule keeps the lists for the sparse AS4 scene, gives them up where every tile
// sees every sphere and no walk can stop early (three spheres around the eye), and keeps
// them where the early exit will cut the walk (covering spheres in front of the eye).
TEST(TileKernel, AutoChoosesByTheCostRule)
{
    RC_REQUIRE_DEVICE(device);
    Renderer sparse(device, as4Scene());
    Image image;
    sparse.render(512, 512, image);
    EXPECT_TRUE(sparse.tiling().tiled);
    EXPECT_LT(sparse.tiling().mean_list_per_pixel, 0.5);

    Scene around = as4Scene();
    for (Sphere& s : around.spheres) {
        s.center = {0, 0, 0};
        s.radius *= 10;
    }
    Renderer dense(device, around);
    dense.render(64, 64, image);
    EXPECT_FALSE(dense.tiling().tiled);
    EXPECT_DOUBLE_EQ(dense.tiling().mean_list_per_pixel, 3.0);

    // Eight spheres one behind another, each covering the whole view: every tile lists all
    // eight, but the first one ends every walk, so the lists are worth it.
    const Scene stacked = test::coveringStack(8);
    Renderer front(device, stacked);
    front.render(64, 64, image);
    EXPECT_DOUBLE_EQ(front.tiling().mean_list_per_pixel, 8.0);
    EXPECT_TRUE(front.tiling().tiled);
    test::expectMatchesReference(image, stacked);
}

} // namespace
} // namespace rc
