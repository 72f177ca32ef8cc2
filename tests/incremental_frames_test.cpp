// A drag's frames: after only sphere 1's material changes, Renderer::renderChanges reruns
// the kernel over just the tiles whose lists hold sphere 1. Each such frame must equal, bit
// for bit, a full render with the current values, after long runs of changes, with rows
// that line up with the lanes and with padded ones; anything else that changed (the size,
// the camera) renders everything.
#include "host/render/renderer.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "random_scenes.h"
#include "reference_agreement.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

namespace rc {
namespace {

Image fullFrame(const cl::Device& device, Scene scene, double ksm, double ksp, int w, int h,
                const RendererOptions& options)
{
    scene.spheres[scene.edited_sphere].material.ksm = ksm;
    scene.spheres[scene.edited_sphere].material.ksp = ksp;
    Image image;
    Renderer(device, scene, options).render(w, h, image);
    return image;
}

constexpr int kEveryFewChanges = 7;

// Pixels outside `rect` are the same in both.
void expectUnchangedOutside(const Image& before, const Image& after, const PixelRect& rect)
{
    for (int j = 0; j < after.height; ++j)
        for (int i = 0; i < after.width; ++i) {
            if (i >= rect.x0 && i < rect.x1 && j >= rect.y0 && j < rect.y1)
                continue;
            for (int c = 0; c < kBytesPerPixel; ++c)
                ASSERT_EQ(before.pixel(i, j)[c], after.pixel(i, j)[c])
                    << "pixel (" << i << ", " << j << ") outside the changed rectangle";
        }
}

void dragAndCompare(const cl::Device& device, const Scene& scene, int w, int h, int changes,
                    const RendererOptions& options = {})
{
    Renderer renderer(device, scene, options);
    Renderer full(device, scene, options); // the same values, every frame rendered whole
    Image frame, whole;
    EXPECT_EQ(renderer.renderChanges(w, h, frame), (PixelRect{0, 0, w, h})); // the first: all
    ASSERT_TRUE(renderer.tiling().tiled);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> unit(0, 1);
    double ksm = 0, ksp = 1;
    for (int k = 0; k < changes; ++k) {
        ksm = unit(rng);
        ksp = k % kEveryFewChanges == 1 ? 0 : std::pow(1000.0, unit(rng)); // 0^0 = 1 too
        renderer.setEditedSphereMaterial(ksm, ksp);
        const Image before = frame;
        const PixelRect changed = renderer.renderChanges(w, h, frame);
        ASSERT_FALSE(changed.empty());
        EXPECT_LT(double(changed.width()) * changed.height(), 0.5 * w * h) << "not incremental";
        expectUnchangedOutside(before, frame, changed);
        full.setEditedSphereMaterial(ksm, ksp);
        full.render(w, h, whole);
        const auto step = test::compareImages(frame, whole, 0);
        ASSERT_TRUE(step.beyond.empty())
            << "change " << k << ": " << step.beyond.size() << " pixels differ from a full render";
    }
    const auto cmp =
        test::compareImages(frame, fullFrame(device, scene, ksm, ksp, w, h, options), 0);
    EXPECT_TRUE(cmp.beyond.empty()) << cmp.beyond.size() << " pixels differ from a full render";
    // nothing changed: nothing to do
    EXPECT_TRUE(renderer.renderChanges(w, h, frame).empty());
}

// One drag to (ksm, ksp) after a first frame: the frame it gives is the reference's for
// the scene with the edited sphere at those values. Returns that frame.
Image expectDraggedFrameMatchesTheReference(const cl::Device& device, Scene scene, int w, int h,
                                            double ksm, double ksp)
{
    Renderer renderer(device, scene);
    Image frame;
    renderer.render(w, h, frame);
    renderer.setEditedSphereMaterial(ksm, ksp);
    renderer.renderChanges(w, h, frame);
    scene.spheres[scene.edited_sphere].material.ksm = ksm;
    scene.spheres[scene.edited_sphere].material.ksp = ksp;
    test::expectMatchesReference(frame, scene);
    return frame;
}

TEST(IncrementalFrames, LongDragEqualsAFullRenderWithAlignedRows)
{
    RC_REQUIRE_DEVICE(device);
    dragAndCompare(device, as4Scene(), 256, 192, 40);
}

TEST(IncrementalFrames, LongDragEqualsAFullRenderWithPaddedRows)
{
    RC_REQUIRE_DEVICE(device);
    dragAndCompare(device, as4Scene(), 250, 190, 25); // 250 is no multiple of the lanes
}

TEST(IncrementalFrames, ManySphereSceneDragMatchesTheReference)
{
    RC_REQUIRE_DEVICE(device);
    test::RandomSceneShape shape;
    shape.spheres = 200;
    Scene scene = test::randomManySphereScene(5, shape);
    // sphere 1 in view, halfway to the viewport's centre, so that it is nearest somewhere
    const Camera& c = scene.camera;
    const Vec3 towards_centre =
        0.25 * (c.lower_left + c.upper_left + c.lower_right + c.upper_right) - c.eye;
    scene.spheres.front().center = c.eye + 0.5 * towards_centre;
    scene.spheres.front().radius = 0.1 * length(towards_centre);
    dragAndCompare(device, scene, 160, 120, 10);
    expectDraggedFrameMatchesTheReference(device, scene, 160, 120, 0.3, 40);
}

// Any sphere can be the edited one (--edit, a click in the window): a drag of sphere 2 or
// 3 of AS4 is incremental and each frame a full render's bytes, and the frame shows that
// sphere with the dragged values, as the reference renders them.
TEST(IncrementalFrames, AnyEditedSphereDragEqualsAFullRender)
{
    RC_REQUIRE_DEVICE(device);
    for (const std::size_t edited : {1u, 2u}) {
        Scene scene = as4Scene();
        scene.edited_sphere = edited;
        SCOPED_TRACE("editing sphere " + std::to_string(edited + 1));
        dragAndCompare(device, scene, 128, 96, 8);
        const Image frame = expectDraggedFrameMatchesTheReference(device, scene, 128, 96, 0.3, 3);
        EXPECT_FALSE(
            test::compareImages(frame, renderReference(as4Scene(), 128, 96), 2).beyond.empty())
            << "the drag changed nothing the reference sees";
    }
}

// The drag keeps per pixel either each light's lambert and highlight (one or two lights)
// or the diffuse sums and each highlight (none, or three and more): both layouts.
TEST(IncrementalFrames, EveryLightCountEqualsAFullRender)
{
    RC_REQUIRE_DEVICE(device);
    const Scene as4 = as4Scene();
    for (const std::size_t lights : {1, 2, 3, 5}) { // ambient first, then as AS4's alternate
        Scene scene = as4;
        scene.lights.resize(1);
        for (std::size_t k = 1; k < lights + 1; ++k)
            scene.lights.push_back(as4.lights[1 + (k - 1) % 2]);
        SCOPED_TRACE(std::to_string(lights) + " lights besides the ambient one");
        dragAndCompare(device, scene, 128, 96, 8);
    }
    Scene dark = as4;
    dark.lights.resize(1); // the ambient light alone
    SCOPED_TRACE("the ambient light alone");
    dragAndCompare(device, dark, 128, 96, 4);
}

// Every arithmetic and lane count, and sphere 1 on the extended path: the reshaded pixels
// are the full render's bit for bit there too; and with reshading off, the tiles rendered.
TEST(IncrementalFrames, EveryKernelVariantEqualsAFullRender)
{
    RC_REQUIRE_DEVICE(device);
    std::vector<std::pair<std::string, RendererOptions>> variants;
    for (const unsigned lanes : {1u, 4u, 16u})
        for (const KernelArithmetic a :
             {KernelArithmetic::Float, KernelArithmetic::FastFloat, KernelArithmetic::Double}) {
            if (a == KernelArithmetic::Double && !deviceSupportsDouble(device))
                continue;
            RendererOptions o;
            o.arithmetic = a;
            o.lanes = lanes;
            variants.emplace_back(arithmeticName(a) + ", " + std::to_string(lanes) + " lanes", o);
        }
    RendererOptions extended;
    extended.extended = ExtendedPath::FloatFloat;
    extended.extended_spheres = ExtendedSpheres::Every;
    variants.emplace_back("every sphere on float-float", extended);
    RendererOptions rendered;
    rendered.reshade_drags = false;
    variants.emplace_back("tiles rendered, not reshaded", rendered);
    for (const auto& [name, options] : variants) {
        SCOPED_TRACE(name);
        dragAndCompare(device, as4Scene(), 160, 120, 6, options);
    }
}

// For ci/oclgrind.sh, which runs it under Oclgrind's checks: the three passes of a drag at
// a size Oclgrind gets through, at every lane count it handles (16 lanes trip its own bug,
// ci/oclgrind/README.md), with both layouts of what a drag keeps. Elsewhere the tests above
// cover the same at larger sizes.
TEST(IncrementalFrames, TinyDragsUnderTheSimulator)
{
    RC_REQUIRE_DEVICE(device);
    if (device.getInfo<CL_DEVICE_NAME>().find("Oclgrind") == std::string::npos)
        GTEST_SKIP() << "for Oclgrind only (ci/oclgrind.sh)";
    Scene ambient_only = as4Scene();
    ambient_only.lights.resize(1);
    for (const unsigned lanes : {1u, 2u, 4u, 8u})
        for (const Scene& scene : {as4Scene(), ambient_only}) {
            SCOPED_TRACE(std::to_string(lanes) + " lanes, " + std::to_string(scene.lights.size()) +
                         " light(s)");
            RendererOptions options;
            options.lanes = lanes;
            dragAndCompare(device, scene, 33, 20, 3, options);
        }
}

// A traced program's drag (kernels/traced_drag.cl): the record pass, then reshading, with
// shadows and mirrors, each frame equal to a full render; the secondary rays through every
// sphere and through the BVH.
TEST(IncrementalFrames, TracedDragsUnderTheSimulator)
{
    RC_REQUIRE_DEVICE(device);
    if (device.getInfo<CL_DEVICE_NAME>().find("Oclgrind") == std::string::npos)
        GTEST_SKIP() << "for Oclgrind only (ci/oclgrind.sh)";
    Scene traced = as4Scene();
    for (Sphere& sphere : traced.spheres)
        sphere.material.kr = {0.5, 0.5, 0.5};
    for (Light& light : traced.lights)
        if (auto* d = std::get_if<DirectionalLight>(&light))
            d->shadows = true;
        else if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = true;
    constexpr int kWidth = 17, kHeight = 13;
    const Scene many = test::randomTracedScene(5, 3); // 40 spheres: the BVH (kernels/bvh.cl)
    for (const unsigned lanes : {1u, 4u})
        for (const bool bvh : {false, true}) {
            SCOPED_TRACE(std::to_string(lanes) + " lanes" + (bvh ? ", the BVH" : ""));
            RendererOptions options;
            options.lanes = lanes;
            options.secondary = bvh ? SecondaryRays::Bvh : SecondaryRays::AllSpheres;
            const Scene& scene = bvh ? many : traced;
            Renderer renderer(device, scene, options);
            Image frame;
            renderer.render(kWidth, kHeight, frame);
            for (const auto& [ksm, ksp] : {std::pair{0.2, 0.0}, {0.8, 40.0}, {0.5, 3.0}}) {
                renderer.setEditedSphereMaterial(ksm, ksp);
                renderer.renderChanges(kWidth, kHeight, frame);
                const auto cmp = test::compareImages(
                    frame, fullFrame(device, scene, ksm, ksp, kWidth, kHeight, options), 0);
                EXPECT_TRUE(cmp.beyond.empty()) << cmp.beyond.size() << " pixels differ";
            }
        }
}

TEST(IncrementalFrames, OtherChangesRenderEverything)
{
    RC_REQUIRE_DEVICE(device);
    Scene scene = as4Scene();
    Renderer renderer(device, scene);
    Image frame;
    renderer.render(128, 128, frame);
    renderer.setEditedSphereMaterial(0.5, 10);
    EXPECT_EQ(renderer.renderChanges(96, 128, frame), (PixelRect{0, 0, 96, 128})); // new size
    Camera moved = scene.camera;
    moved.eye.x += 0.3;
    renderer.setCamera(moved);
    EXPECT_EQ(renderer.renderChanges(96, 128, frame), (PixelRect{0, 0, 96, 128})); // new camera
    Image other; // a frame this renderer did not draw
    other = frame;
    renderer.setEditedSphereMaterial(0.6, 10);
    EXPECT_EQ(renderer.renderChanges(96, 128, other), (PixelRect{0, 0, 96, 128}));
}

} // namespace
} // namespace rc
