// Numerical stability: the hard cases of docs/spec.md (tests/scenes/*.json, made by
// make_hard_scenes.py), rendered by the kernel and by the double reference.
//
// Tolerance: at most kMaxShareOff of the pixels may differ by more than 2/255. The
// acceptance bound is 0.5%; we hold the default mode to a tenth of it.
//
// Every device passes them in the default mode: the spheres the conditioning model finds
// beyond float take the extended path (fp64 or float-float), so a device without fp64
// (rusticl) needs no exception. The tests also show that they can tell a good kernel from
// a bad one: the textbook quadratic in float (fast mode) fails them, and so does plain
// float on the scenes the conditioning model extends.
#include "host/errors.h"
#include "host/reference/reference.h"
#include "host/render/conditioning.h"
#include "host/render/float_range.h"
#include "host/render/renderer.h"
#include "host/render/view_precision.h"
#include "host/scene/camera_motion.h"
#include "host/scene/scene_file.h"
#include "image_compare.h"
#include "opencl_test_device.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <optional>
#include <set>

namespace rc {
namespace {

constexpr int kLevels = 2;
constexpr double kMaxShareOff = 0.0005;

SceneFile hardScene(const std::string& name)
{
    return loadSceneFile(std::string(RAYCASTER_SOURCE_DIR "/tests/scenes/") + name + ".json");
}

// Share of pixels off by more than kLevels/255, and the largest difference.
struct Outcome {
    double share_off = 0;
    int max_delta = 0;
};

RendererOptions plain(KernelArithmetic arithmetic)
{
    return {arithmetic, 0};
}

RendererOptions extendedPath(ExtendedPath path, ExtendedSpheres spheres)
{
    RendererOptions o;
    o.extended = path;
    o.extended_spheres = spheres;
    return o;
}

Outcome renderAndCompare(const cl::Device& device, const SceneFile& f,
                         const RendererOptions& options)
{
    const int w = f.width.value_or(kAs4ImageSize), h = f.height.value_or(kAs4ImageSize);
    Image image;
    Renderer(device, f.scene, options).render(w, h, image);
    const auto cmp = test::compareImages(image, renderReference(f.scene, w, h), kLevels);
    return {double(cmp.beyond.size()) / (double(w) * h), cmp.max_delta};
}

std::ostream& operator<<(std::ostream& out, const Outcome& o)
{
    return out << o.share_off * 100 << "% of pixels off by more than " << kLevels << "/255, max "
               << o.max_delta << "/255";
}

const char* const kScenes[] = {"far_sphere_1e3",
                               "far_sphere_1e4_oblique",
                               "far_sphere_1e5_oblique",
                               "eye_far_from_zero",
                               "grazing_silhouette",
                               "tiny_sphere",
                               "huge_sphere_horizon",
                               "huge_sphere_eye_grazing",
                               "eye_inside_sphere",
                               "light_inside_and_on_sphere",
                               "extreme_materials",
                               "parallel_light_and_behind_eye"};

class HardCase : public ::testing::TestWithParam<const char*> {};

TEST_P(HardCase, DefaultModeMatchesDoubleReference)
{
    RC_REQUIRE_DEVICE(device);
    const SceneFile f = hardScene(GetParam());
    const int w = f.width.value_or(kAs4ImageSize), h = f.height.value_or(kAs4ImageSize);
    // What a headless run picks: sphere 1's exponent as the file gives it.
    const ArithmeticChoice choice =
        chooseArithmetic(Precision::Precise, f.scene, w, h, EditedSphereExponent::AsGiven, device);
    const Outcome o = renderAndCompare(device, f, rendererOptionsFor(choice));
    std::cout << "  " << GetParam() << " (" << arithmeticName(choice.arithmetic) << ", extended "
              << extendedPathName(choice.extended) << "): " << o << "\n";
    EXPECT_EQ(choice.note.find("warning"), std::string::npos) << choice.note;
    EXPECT_LE(o.share_off, kMaxShareOff) << o;
}

// Both extended paths on every scene, whichever the device would pick: float-float for
// the spheres beyond float, float-float for every sphere (--precision float-float), and
// fp64 for the spheres beyond float where the device has it.
TEST_P(HardCase, ExtendedPathsMatchDoubleReference)
{
    RC_REQUIRE_DEVICE(device);
    const SceneFile f = hardScene(GetParam());
    std::vector<std::pair<std::string, RendererOptions>> paths{
        {"float-float beyond float",
         extendedPath(ExtendedPath::FloatFloat, ExtendedSpheres::BeyondFloat)},
        {"float-float everywhere", extendedPath(ExtendedPath::FloatFloat, ExtendedSpheres::Every)}};
    if (deviceSupportsDouble(device))
        paths.emplace_back("fp64 beyond float",
                           extendedPath(ExtendedPath::Fp64, ExtendedSpheres::BeyondFloat));
    for (const auto& [name, options] : paths) {
        const Outcome o = renderAndCompare(device, f, options);
        std::cout << "  " << GetParam() << " (" << name << "): " << o << "\n";
        EXPECT_LE(o.share_off, kMaxShareOff) << name << ": " << o;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, HardCase, ::testing::ValuesIn(kScenes));

// Where the model says float is enough, float alone must pass; where it says beyond, float
// alone must visibly fail on at least the farthest sphere (else the model wastes speed).
TEST(HardCaseConditioning, ModelExtendsExactlyWhatFloatCannotDo)
{
    RC_REQUIRE_DEVICE(device);
    for (const char* name : kScenes) {
        const SceneFile f = hardScene(name);
        const int w = f.width.value_or(kAs4ImageSize), h = f.height.value_or(kAs4ImageSize);
        const FloatConditioning c =
            assessFloatConditioning(f.scene, w, h, EditedSphereExponent::AsGiven);
        const Outcome float_only = renderAndCompare(device, f, plain(KernelArithmetic::Float));
        std::cout << "  " << name << ": beyond float " << c.beyond_float << " (normal "
                  << c.normal_error << ", silhouette " << c.silhouette_error << " px, clearance "
                  << c.clearance_error << "); float: " << float_only << "\n";
        if (!c.beyond_float) {
            EXPECT_LE(float_only.share_off, kMaxShareOff)
                << name << " passes as float only narrowly";
        }
    }
    const SceneFile farthest = hardScene("far_sphere_1e5_oblique");
    EXPECT_GT(renderAndCompare(device, farthest, plain(KernelArithmetic::Float)).share_off,
              10 * kMaxShareOff)
        << "float passes the farthest sphere: the test no longer tells";
}

TEST(HardCaseConditioning, As4SceneStaysInFloat)
{
    RC_REQUIRE_DEVICE(device);
    for (const auto first : {EditedSphereExponent::AsGiven, EditedSphereExponent::Draggable}) {
        EXPECT_FALSE(assessFloatConditioning(as4Scene(), 3840, 2160, first).beyond_float);
        const auto choice =
            chooseArithmetic(Precision::Precise, as4Scene(), 3840, 2160, first, device);
        EXPECT_EQ(choice.arithmetic, KernelArithmetic::Float);
        EXPECT_EQ(choice.extended, ExtendedPath::None); // the AS4 path stays pure float
    }
}

// A headless frame renders sphere 1's exponent as given, so it is judged by that one;
// the viewer judges it by the highest a drag can reach. Moving sphere 1 (exponent 1) away
// grows only the normal's error, so there is a distance where the drag's exponent needs
// fp64 and the frame's own does not, and float renders that frame right.
TEST(HardCaseConditioning, HeadlessJudgesSphereOneByTheExponentItRenders)
{
    RC_REQUIRE_DEVICE(device);
    constexpr int kSize = 256;
    constexpr double kStep = 1.25;
    Scene scene = as4Scene();
    scene.spheres[0].material.ksp = 1;
    const Vec3 start = scene.spheres[0].center;
    bool found = false;
    for (double scale = 1; scale < 1e6 && !found; scale *= kStep) {
        scene.spheres[0].center = scale * start;
        found = assessFloatConditioning(scene, kSize, kSize, EditedSphereExponent::Draggable)
                    .beyond_float;
    }
    ASSERT_TRUE(found) << "no distance makes the drag's exponent need fp64";
    EXPECT_FALSE(
        assessFloatConditioning(scene, kSize, kSize, EditedSphereExponent::AsGiven).beyond_float);
    const auto headless = chooseArithmetic(Precision::Precise, scene, kSize, kSize,
                                           EditedSphereExponent::AsGiven, device);
    EXPECT_EQ(headless.arithmetic, KernelArithmetic::Float);
    EXPECT_EQ(headless.extended, ExtendedPath::None);
    const auto viewer = chooseArithmetic(Precision::Precise, scene, kSize, kSize,
                                         EditedSphereExponent::Draggable, device);
    EXPECT_EQ(viewer.arithmetic, KernelArithmetic::Float);
    EXPECT_EQ(viewer.extended, preferredExtendedPath(device));
    EXPECT_EQ(spheresBeyondFloat(scene, kSize, kSize, EditedSphereExponent::Draggable),
              (std::vector<bool>{true, false, false}));
    Image image;
    Renderer(device, scene, {KernelArithmetic::Float, 0}).render(kSize, kSize, image);
    const auto cmp = test::compareImages(image, renderReference(scene, kSize, kSize), kLevels);
    EXPECT_LE(double(cmp.beyond.size()) / (kSize * kSize), kMaxShareOff) << cmp.max_delta;
}

// The camera moving as the window moves it (viewer/viewer.cpp): one renderer, its camera set
// at each step, and a renderer built for the view where the first one's arithmetic does not
// cover it (precisionTheViewLacks). Each frame against the double reference, as the hard cases.
class MovingCamera {
public:
    MovingCamera(const cl::Device& device, Scene scene, int size)
        : device_(device), scene_(std::move(scene)), size_(size)
    {
    }

    // The frame at `camera`, compared; returns the outcome and the arithmetic it took.
    Outcome frameAt(const Camera& camera, std::string& arithmetic)
    {
        scene_.camera = camera;
        if (!renderer_)
            renderer_.emplace(
                device_, scene_,
                rendererOptionsFor(chooseArithmetic(Precision::Precise, scene_, size_, size_,
                                                    EditedSphereExponent::Draggable, device_)));
        else if (const auto need = precisionTheViewLacks(*renderer_, scene_, size_, size_,
                                                         EditedSphereExponent::Draggable))
            renderer_.emplace(device_, scene_, rendererOptionsFor(*need));
        else
            renderer_->setCamera(camera);
        arithmetic = std::string(arithmeticName(renderer_->config().arithmetic)) + ", extended " +
                     extendedPathName(renderer_->config().extended);
        Image image;
        renderer_->render(size_, size_, image);
        const auto cmp = test::compareImages(image, renderReference(scene_, size_, size_), kLevels);
        return {double(cmp.beyond.size()) / (double(size_) * size_), cmp.max_delta};
    }

private:
    const cl::Device& device_;
    Scene scene_;
    int size_;
    std::optional<Renderer> renderer_;
};

constexpr int kMovingCameraSize = 160;

Scene shifted(Scene s, Vec3 by)
{
    for (Vec3* p : {&s.camera.eye, &s.camera.lower_left, &s.camera.upper_left,
                    &s.camera.lower_right, &s.camera.upper_right})
        *p = *p + by;
    for (Sphere& sphere : s.spheres)
        sphere.center = sphere.center + by;
    for (Light& light : s.lights)
        if (auto* point = std::get_if<PointLight>(&light))
            point->position = point->position + by;
    return s;
}

TEST(HardCaseCameraMoves, AnOrbitFarFromTheOriginStaysWithinTheTolerance)
{
    RC_REQUIRE_DEVICE(device);
    const Vec3 far{3e4, -2e4, 1e4};
    const Scene scene = shifted(as4Scene(), far);
    MovingCamera moving(device, scene, kMovingCameraSize);
    Camera camera = scene.camera;
    const Vec3 pivot = scene.spheres[2].center;
    constexpr int kSteps = 8;
    for (int k = 0; k < kSteps; ++k) {
        std::string arithmetic;
        const Outcome o = moving.frameAt(camera, arithmetic);
        std::cout << "  orbit step " << k << " (" << arithmetic << "): " << o << "\n";
        EXPECT_LE(o.share_off, kMaxShareOff) << "step " << k << ": " << o;
        camera = orbit(camera, pivot, {0, 1, 0}, 2 * std::numbers::pi / kSteps, 0.1);
    }
}

TEST(HardCaseCameraMoves, ADollyIntoASphereStaysWithinTheTolerance)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = as4Scene();
    MovingCamera moving(device, scene, kMovingCameraSize);
    Camera camera = scene.camera;
    const Sphere& target = scene.spheres[2];
    for (int k = 0; length(camera.eye - target.center) > 0.5 * target.radius; ++k) {
        ASSERT_LT(k, 40) << "the dolly does not reach the sphere";
        std::string arithmetic;
        const Outcome o = moving.frameAt(camera, arithmetic);
        std::cout << "  dolly step " << k << ", " << length(camera.eye - target.center)
                  << " from the centre (" << arithmetic << "): " << o << "\n";
        EXPECT_LE(o.share_off, kMaxShareOff) << "step " << k << ": " << o;
        camera = dolly(camera, target.center, 0.3, 1e-3);
    }
}

// A view that leaves float's reach on the way: far from the origin, the spheres are small
// on screen from far away (float is enough) and not from near (the extended path is needed).
// The moving camera must switch on the way in and stay within the tolerance throughout.
TEST(HardCaseCameraMoves, AViewThatLeavesFloatsReachGetsTheExtendedPath)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = shifted(as4Scene(), {1e3, 5e2, -1e3});
    const Sphere& target = scene.spheres[2];
    Camera camera = travel(scene.camera, {0, 0, -1000}); // back: every sphere a few pixels
    Scene far_view = scene;
    far_view.camera = camera;
    const ArithmeticChoice start =
        chooseArithmetic(Precision::Precise, far_view, kMovingCameraSize, kMovingCameraSize,
                         EditedSphereExponent::Draggable, device);
    ASSERT_EQ(start.extended, ExtendedPath::None) << "the far view needs more than float already";
    MovingCamera moving(device, scene, kMovingCameraSize);
    std::set<std::string> taken;
    for (int k = 0; length(camera.eye - target.center) > 2 * target.radius; ++k) {
        ASSERT_LT(k, 60) << "the dolly does not reach the sphere";
        std::string arithmetic;
        const Outcome o = moving.frameAt(camera, arithmetic);
        taken.insert(arithmetic);
        EXPECT_LE(o.share_off, kMaxShareOff)
            << "step " << k << ", " << length(camera.eye - target.center) << " from the centre ("
            << arithmetic << "): " << o;
        camera = dolly(camera, target.center, 0.3, 1e-3);
    }
    EXPECT_GE(taken.size(), 2u) << "the dolly never needed more than float";
    for (const std::string& a : taken)
        std::cout << "  took " << a << "\n";
}

// Values beyond float's range (float_range.h), each of which a float kernel rendered
// wrong by up to 255/255: the default mode renders them in fp64 and matches the double
// reference; without fp64 it refuses, naming the field; fast mode refuses.
TEST(HardCaseFloatRange, BeyondFloatsRangeRendersInFp64OrIsRefused)
{
    RC_REQUIRE_DEVICE(device);
    constexpr int kSize = 128;
    std::vector<std::pair<std::string, Scene>> cases;
    Scene eye_in_huge = as4Scene();
    eye_in_huge.spheres.push_back({{0, 0, 0}, 1e20, {0.3, 0.6, 0.9}, {0.5, 0.5, 0.2, 10, 0}});
    cases.emplace_back("spheres[3].radius", eye_in_huge);
    Scene bright = as4Scene();
    bright.spheres[1].color = {1e39, 0.4, 0.5};
    cases.emplace_back("spheres[1].color[0]", bright);
    Scene bright_light = as4Scene();
    std::get<PointLight>(bright_light.lights[2]).color = {0.2, 4e38, 0.2};
    cases.emplace_back("lights[2].color[1]", bright_light);
    Scene tiny_exponent = as4Scene();
    tiny_exponent.spheres[0].material.ksp = 1e-46;
    cases.emplace_back("spheres[0].material.ksp", tiny_exponent);
    for (const auto& [field, scene] : cases) {
        SCOPED_TRACE(field);
        validateScene(scene, "test");
        const auto problem = floatRangeProblem(scene);
        ASSERT_TRUE(problem);
        EXPECT_EQ(problem->field, field);
        EXPECT_THROW(chooseArithmetic(Precision::Fast, scene, kSize, kSize,
                                      EditedSphereExponent::AsGiven, device),
                     UsageError);
        if (!deviceSupportsDouble(device)) {
            EXPECT_THROW(chooseArithmetic(Precision::Precise, scene, kSize, kSize,
                                          EditedSphereExponent::AsGiven, device),
                         RuntimeFailure);
            continue;
        }
        const auto choice = chooseArithmetic(Precision::Precise, scene, kSize, kSize,
                                             EditedSphereExponent::AsGiven, device);
        EXPECT_EQ(choice.arithmetic, KernelArithmetic::Double);
        EXPECT_NE(choice.note.find(field), std::string::npos) << choice.note;
        Image image;
        Renderer(device, scene, rendererOptionsFor(choice)).render(kSize, kSize, image);
        const auto cmp = test::compareImages(image, renderReference(scene, kSize, kSize), kLevels);
        EXPECT_LE(double(cmp.beyond.size()) / (kSize * kSize), kMaxShareOff) << cmp.max_delta;
    }
}

// Discrimination: the textbook quadratic in float (fast mode) fails the far spheres.
TEST(HardCaseDiscrimination, TextbookFloatRootsFailTheFarSpheres)
{
    RC_REQUIRE_DEVICE(device);
    for (const char* name :
         {"far_sphere_1e3", "far_sphere_1e4_oblique", "far_sphere_1e5_oblique"}) {
        const Outcome o =
            renderAndCompare(device, hardScene(name), plain(KernelArithmetic::FastFloat));
        std::cout << "  " << name << " (textbook float): " << o << "\n";
        EXPECT_GT(o.share_off, kMaxShareOff) << name;
    }
}

} // namespace
} // namespace rc
