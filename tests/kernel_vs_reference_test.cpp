// The kernel on the OpenCL device against the double-precision scalar reference, with
// the tolerance of tests/reference_agreement.h.
#include "host/reference/reference.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "reference_agreement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

namespace rc {
namespace {

constexpr int kTolerance = test::kReferenceTolerance;

void expectMatchesReference(const cl::Device& device, const Scene& scene, int width, int height)
{
    Renderer renderer(device, scene);
    Image kernel_image;
    renderer.render(width, height, kernel_image);
    test::expectMatchesReference(kernel_image, scene);
}

struct Size {
    int width, height;
};

struct Sphere1Material {
    double ksm, ksp;
};

class KernelMatchesReference : public ::testing::TestWithParam<std::tuple<Size, Sphere1Material>> {
};

TEST_P(KernelMatchesReference, EveryPixelWithinOneLevel)
{
    RC_REQUIRE_DEVICE(device);
    const auto [size, material] = GetParam();
    Scene scene = as4Scene();
    scene.spheres[0].material.ksm = material.ksm;
    scene.spheres[0].material.ksp = material.ksp;
    expectMatchesReference(device, scene, size.width, size.height);
}

std::string paramName(const ::testing::TestParamInfo<KernelMatchesReference::ParamType>& info)
{
    const auto [size, m] = info.param;
    auto number = [](double v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.')
            s.pop_back();
        for (auto& ch : s)
            if (ch == '.')
                ch = 'p';
        return s;
    };
    return std::to_string(size.width) + "x" + std::to_string(size.height) + "_ksm" + number(m.ksm) +
           "_ksp" + number(m.ksp);
}

// The AS4 values, then the edges docs/spec.md, "Hard cases", names: ksm 0 and 1, ksp 0, 1 and 1000.
INSTANTIATE_TEST_SUITE_P(
    DefaultScene, KernelMatchesReference,
    ::testing::Combine(::testing::Values(Size{1, 1}, Size{17, 13}, Size{512, 512}, Size{640, 480}),
                       ::testing::Values(Sphere1Material{1, 150}, Sphere1Material{0, 150},
                                         Sphere1Material{0.5, 0}, Sphere1Material{1, 1},
                                         Sphere1Material{0, 1000})),
    paramName);

INSTANTIATE_TEST_SUITE_P(FullHd, KernelMatchesReference,
                         ::testing::Combine(::testing::Values(Size{1920, 1080}),
                                            ::testing::Values(Sphere1Material{1, 150},
                                                              Sphere1Material{0.25, 3})),
                         paramName);

// Every lane count gives the same pixels: the vector width is a speed choice only.
TEST(KernelLanes, EveryWidthAgrees)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = as4Scene();
    constexpr int kWidth = 37, kHeight = 11; // not a multiple of any lane count
    Image scalar;
    Renderer(device, scene, {KernelArithmetic::Float, 1}).render(kWidth, kHeight, scalar);
    for (unsigned lanes : {2u, 4u, 8u, 16u}) {
        Image vector;
        Renderer(device, scene, {KernelArithmetic::Float, lanes}).render(kWidth, kHeight, vector);
        EXPECT_LE(test::compareImages(scalar, vector, 0).max_delta, kTolerance)
            << "lanes " << lanes;
    }
}

// Changing sphere 1's material between frames takes effect without a new Renderer, and
// a later frame at another size reallocates correctly.
TEST(KernelFrames, MaterialAndSizeChangeBetweenFrames)
{
    RC_REQUIRE_DEVICE(device);
    Scene scene = as4Scene();
    Renderer renderer(device, scene);
    Image image;
    renderer.render(64, 64, image);
    renderer.setEditedSphereMaterial(0.0, 5.0);
    renderer.render(96, 80, image);
    scene.spheres[0].material.ksm = 0.0;
    scene.spheres[0].material.ksp = 5.0;
    const Image reference = renderReference(scene, 96, 80);
    EXPECT_LE(test::compareImages(image, reference, kTolerance).max_delta, kTolerance);
}

// Scenes of every structure the program specialises on: 1 to 6 spheres, 0 to 3 lights of
// each kind, random materials, a coloured background. Seeded; the seed is printed on
// failure.
Scene randomScene(std::mt19937& rng)
{
    std::uniform_real_distribution<double> unit(0, 1), centred(-1, 1);
    std::uniform_int_distribution<int> spheres(1, 6), lights(0, 3);
    Scene s = as4Scene();
    s.background = {0.3 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng)};
    s.spheres.clear();
    for (int k = spheres(rng); k > 0; --k) {
        Sphere sp;
        sp.center = {3 * centred(rng), 3 * centred(rng), -6 - 10 * unit(rng)};
        sp.radius = 0.3 + 1.5 * unit(rng);
        sp.color = {unit(rng), unit(rng), unit(rng)};
        sp.material = {0.5 * unit(rng), unit(rng), unit(rng), 200 * unit(rng) * unit(rng),
                       unit(rng)};
        s.spheres.push_back(sp);
    }
    s.lights.clear();
    for (int k = lights(rng); k > 0; --k)
        s.lights.push_back(AmbientLight{{0.4 * unit(rng), 0.4 * unit(rng), 0.4 * unit(rng)}});
    for (int k = lights(rng); k > 0; --k)
        s.lights.push_back(DirectionalLight{{centred(rng), centred(rng), centred(rng) - 0.1},
                                            {unit(rng), unit(rng), unit(rng)}});
    for (int k = lights(rng); k > 0; --k)
        s.lights.push_back(PointLight{{4 * centred(rng), 4 * centred(rng), -8 * unit(rng)},
                                      {1.5 * unit(rng), 1.5 * unit(rng), 1.5 * unit(rng)}});
    return s;
}

TEST(KernelRandomScenes, EveryStructureMatchesTheReference)
{
    RC_REQUIRE_DEVICE(device);
    constexpr int kScenes = 12;
    constexpr int kSize = 48;
    for (unsigned seed = 1; seed <= kScenes; ++seed) {
        std::mt19937 rng(seed);
        const Scene scene = randomScene(rng);
        SCOPED_TRACE("seed " + std::to_string(seed));
        expectMatchesReference(device, scene, kSize, kSize);
    }
}

// Only the highlights lit: no ambient or diffuse term, a point light a million times
// AS4's. Where ks S I x^ksp is under 1, x^ksp is under 2e-6, and a highlight dropped
// below a fixed 2^-24 would lose up to 0.03, eight levels, across every highlight's
// fringe. The floor scales with the scene (host/render/highlight_floor.h), so every pixel
// stays within the tolerance of the reference.
Scene highlightsOnly(double intensity)
{
    Scene scene = as4Scene();
    for (Sphere& s : scene.spheres)
        s.material.ka = s.material.kd = 0;
    scene.lights = {PointLight{{0, 0, -14}, {intensity, intensity, intensity}}};
    return scene;
}

TEST(KernelHighlightFloor, BrightLightKeepsEveryHighlightsFringe)
{
    RC_REQUIRE_DEVICE(device);
    constexpr double kMillionTimesAs4 = 1.39e6;
    constexpr int kSize = 256;
    const Scene scene = highlightsOnly(kMillionTimesAs4);
    expectMatchesReference(device, scene, kSize, kSize);
}

TEST(KernelDouble, MatchesReferenceWhereFp64Exists)
{
    RC_REQUIRE_DEVICE(device);
    if (!deviceSupportsDouble(device))
        GTEST_SKIP() << "device has no fp64";
    const Scene scene = as4Scene();
    Image image;
    Renderer(device, scene, {KernelArithmetic::Double, 0}).render(128, 128, image);
    EXPECT_LE(test::compareImages(image, renderReference(scene, 128, 128), kTolerance).max_delta,
              kTolerance);
}

} // namespace
} // namespace rc
