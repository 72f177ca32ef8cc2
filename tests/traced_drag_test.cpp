// A traced program's drag (kernels/traced_drag.cl, host/render/traced_drag.h): every frame
// of it equals a full render at the same ksm and ksp bit for bit, on the three raytrace
// scenes and a seeded random one, tiled and not, at every lane count; the pixels outside
// the rectangle it returns are the previous frame's; after its first frame it reshades
// rather than renders; and where the slots run out or a path meets the edited sphere
// more often than a slot keeps, the work-items that trace again are exact too.
#include "bench/raytrace_scenes.h"
#include "far_cluster_scenes.h"
#include "host/render/renderer.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "random_scenes.h"
#include "reference_agreement.h"
#include "test_lanes.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace rc {
namespace {

constexpr int kWidth = 160, kHeight = 120;

// Every (ksm, ksp) a drag passes through here: ksp 0 lights what no other exponent does
// (0^0 = 1), 1e4 narrows the highlights to a few pixels.
const std::vector<std::pair<double, double>> kDragPath = {
    {0.0, 20.0}, {0.7, 3.0}, {0.3, 0.0}, {1.0, 1e4}, {0.5, 150.0}};

Image fullRender(const cl::Device& device, Scene scene, double ksm, double ksp,
                 const RendererOptions& options)
{
    scene.spheres[scene.edited_sphere].material.ksm = ksm;
    scene.spheres[scene.edited_sphere].material.ksp = ksp;
    Renderer renderer(device, scene, options);
    Image image;
    renderer.render(kWidth, kHeight, image);
    return image;
}

// Whether `after` equals `before` outside `rect`.
bool sameOutside(const Image& before, const Image& after, const PixelRect& rect)
{
    for (int j = 0; j < after.height; ++j)
        for (int i = 0; i < after.width; ++i) {
            const bool inside = i >= rect.x0 && i < rect.x1 && j >= rect.y0 && j < rect.y1;
            if (!inside && !std::equal(before.pixel(i, j), before.pixel(i, j) + kBytesPerPixel,
                                       after.pixel(i, j)))
                return false;
        }
    return true;
}

// Drags along kDragPath; returns the rectangles the frames after the first returned.
std::vector<PixelRect> expectDragExact(const cl::Device& device, const Scene& scene,
                                       const RendererOptions& options, const std::string& what)
{
    Renderer dragged(device, scene, options);
    Image frame;
    dragged.render(kWidth, kHeight, frame);
    std::vector<PixelRect> later;
    for (std::size_t k = 0; k < kDragPath.size(); ++k) {
        const auto [ksm, ksp] = kDragPath[k];
        const Image before = frame;
        dragged.setEditedSphereMaterial(ksm, ksp);
        const PixelRect changed = dragged.renderChanges(kWidth, kHeight, frame);
        const std::string at =
            what + " at ksm " + std::to_string(ksm) + " ksp " + std::to_string(ksp);
        const auto cmp =
            test::compareImages(frame, fullRender(device, scene, ksm, ksp, options), 0);
        EXPECT_TRUE(cmp.beyond.empty())
            << at << ": " << cmp.beyond.size() << " pixels differ, the first "
            << test::describe(cmp.beyond.front());
        EXPECT_TRUE(sameOutside(before, frame, changed)) << at;
        if (k > 0)
            later.push_back(changed);
    }
    return later;
}

RendererOptions withLanes(unsigned lanes, TileMode tiles)
{
    RendererOptions o;
    o.lanes = lanes;
    o.tiles = tiles;
    return o;
}

TEST(TracedDrag, EveryFrameEqualsAFullRender)
{
    RC_REQUIRE_DEVICE(device);
    const std::pair<const char*, Scene> named[] = {
        {"as4_shadows", scenes::as4Shadows()},
        {"as4_mirrors", scenes::as4Mirrors()},
        {"hall_of_mirrors", scenes::hallOfMirrors()},
        {"random seed 4 depth 5", test::randomTracedScene(4, 5)}};
    // the eye rays tiled at a vector width and at scalar work-items, and not tiled
    const std::pair<unsigned, TileMode> launches[] = {
        {16, TileMode::Always}, {1, TileMode::Always}, {16, TileMode::Never}};
    for (const auto& [name, scene] : named)
        for (const auto& [lanes, tiles] : launches)
            if (test::laneCountTested(device, lanes, {16, 1}))
                expectDragExact(device, scene, withLanes(lanes, tiles),
                                std::string(name) + " lanes " + std::to_string(lanes) +
                                    (tiles == TileMode::Always ? " tiled" : " all spheres"));
}

// The AS4 mirrors scene shrunk and moved 1e5 from 0, every sphere on the float-float path,
// its shadow and reflected rays from float-float positions: tiled and not.
TEST(TracedDrag, FarFromZeroOnTheExtendedPath)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = test::shrunkAndMovedFar(scenes::as4Mirrors(), 0.01);
    for (TileMode tiles : {TileMode::Always, TileMode::Never}) {
        RendererOptions options = test::floatFloatForEverySphere();
        options.lanes = 16;
        options.tiles = tiles;
        expectDragExact(device, scene, options,
                        tiles == TileMode::Always ? "far, tiled" : "far, all spheres");
    }
}

// The AS4 mirrors scene: after the record frame, a drag reshades the work-items that meet
// sphere 1 (directly or in a mirror) and returns their rectangle, not the whole frame.
TEST(TracedDrag, LaterFramesChangeOnlyWhereSphere1IsSeen)
{
    RC_REQUIRE_DEVICE(device);
    const auto later = expectDragExact(device, scenes::as4Mirrors(), {}, "as4_mirrors");
    ASSERT_FALSE(later.empty());
    const PixelRect whole{0, 0, kWidth, kHeight};
    for (const PixelRect& rect : later) {
        EXPECT_FALSE(rect.empty());
        EXPECT_NE(rect, whole);
    }
}

// The edited sphere need not be sphere 1: on as4_mirrors, a drag of sphere 3 (seen directly
// and in the other two mirrors) is exact and incremental, and each frame shows sphere 3
// with the dragged values, as the reference renders them.
TEST(TracedDrag, AnyEditedSphereDragIsExact)
{
    RC_REQUIRE_DEVICE(device);
    Scene scene = scenes::as4Mirrors();
    scene.edited_sphere = 2;
    const auto later = expectDragExact(device, scene, {}, "as4_mirrors editing sphere 3");
    ASSERT_FALSE(later.empty());
    for (const PixelRect& rect : later)
        EXPECT_NE(rect, (PixelRect{0, 0, kWidth, kHeight}));
    const auto [ksm, ksp] = kDragPath.back();
    Scene edited = scene;
    edited.spheres[2].material.ksm = ksm;
    edited.spheres[2].material.ksp = ksp;
    test::expectMatchesReference(fullRender(device, scene, ksm, ksp, {}), edited);
    Renderer dragged(device, scene);
    Image frame;
    dragged.render(kWidth, kHeight, frame);
    dragged.setEditedSphereMaterial(ksm, ksp);
    dragged.renderChanges(kWidth, kHeight, frame);
    test::expectMatchesReference(frame, edited);
}

// Slots for a few work-items only (the memory bound simulated small): the others trace
// their paths again, and every frame is still exact.
TEST(TracedDrag, WorkItemsBeyondTheSlotsTraceAgain)
{
    RC_REQUIRE_DEVICE(device);
    for (std::size_t bytes : {std::size_t(1), std::size_t(4096)}) {
        RendererOptions options;
        options.traced_drag_bytes = bytes;
        expectDragExact(device, scenes::as4Mirrors(), options,
                        "slots of " + std::to_string(bytes) + " bytes");
    }
}

// Without reshading (RendererOptions::reshade_drags false, to measure the gain) a traced
// drag renders whole frames: the tile subset's kernel knows no shadows or mirrors.
TEST(TracedDrag, WithoutReshadingItRendersWholeFrames)
{
    RC_REQUIRE_DEVICE(device);
    RendererOptions options;
    options.reshade_drags = false;
    options.tiles = TileMode::Always;
    Renderer dragged(device, scenes::as4Mirrors(), options);
    Image frame;
    dragged.render(kWidth, kHeight, frame);
    dragged.setEditedSphereMaterial(0.6, 9);
    EXPECT_EQ(dragged.renderChanges(kWidth, kHeight, frame), (PixelRect{0, 0, kWidth, kHeight}));
    const auto cmp =
        test::compareImages(frame, fullRender(device, scenes::as4Mirrors(), 0.6, 9, options), 0);
    EXPECT_TRUE(cmp.beyond.empty()) << cmp.beyond.size() << " pixels differ";
}

// A new camera between drag frames: what was kept belongs to the old one.
TEST(TracedDrag, ANewCameraStartsAgain)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = scenes::as4Mirrors();
    Renderer dragged(device, scene);
    Image frame;
    dragged.render(kWidth, kHeight, frame);
    dragged.setEditedSphereMaterial(0.2, 30);
    dragged.renderChanges(kWidth, kHeight, frame);
    Scene moved = scene;
    moved.camera.eye.x += 0.5;
    for (Vec3* corner : {&moved.camera.lower_left, &moved.camera.lower_right,
                         &moved.camera.upper_left, &moved.camera.upper_right})
        corner->x += 0.5;
    dragged.setCamera(moved.camera);
    dragged.render(kWidth, kHeight, frame);
    dragged.setEditedSphereMaterial(0.9, 7);
    dragged.renderChanges(kWidth, kHeight, frame);
    dragged.setEditedSphereMaterial(0.4, 60);
    dragged.renderChanges(kWidth, kHeight, frame);
    const auto cmp = test::compareImages(frame, fullRender(device, moved, 0.4, 60, {}), 0);
    EXPECT_TRUE(cmp.beyond.empty()) << cmp.beyond.size() << " pixels differ";
}

} // namespace
} // namespace rc
