// The many-sphere scenes of bench/scene_generators.h: their counts, validity, determinism,
// that they look like what they claim (a field fills the view, a flake is SPD's), and that
// make_scene's file reads back as the same scene.
#include "bench/raytrace_scenes.h"
#include "bench/scene_generators.h"
#include "bench/scene_json.h"
#include "host/reference/reference.h"
#include "host/scene/scene_file.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace rc {
namespace {

constexpr int kSmallWidth = 64, kSmallHeight = 36;
constexpr unsigned kSeed = 7;

struct Named {
    std::string name;
    std::function<Scene()> make;
};

std::vector<Named> everyScene()
{
    std::vector<Named> out;
    for (int n : {1, 3, 10, 100, 1000, 10000, 100000})
        out.push_back({"field " + std::to_string(n), [n] { return scenes::sphereField(n); }});
    out.push_back({"stack 1000", [] { return scenes::depthStack(1000); }});
    out.push_back({"sphereflake 3", [] { return scenes::sphereflake(3); }});
    out.push_back({"sphereflake 4", [] { return scenes::sphereflake(4); }});
    out.push_back({"clutter 1000", [] { return scenes::clutter(1000, kSeed); }});
    return out;
}

// The share of pixels of a small reference image that are not the (black) background.
double coveredShare(const Scene& scene)
{
    const Image image = renderReference(scene, kSmallWidth, kSmallHeight);
    int covered = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            const std::uint8_t* p = image.pixel(i, j);
            covered += (p[0] | p[1] | p[2]) != 0;
        }
    return double(covered) / (double(kSmallWidth) * kSmallHeight);
}

void expectSameVector(Vec3 a, Vec3 b, const std::string& what)
{
    EXPECT_EQ(a.x, b.x) << what;
    EXPECT_EQ(a.y, b.y) << what;
    EXPECT_EQ(a.z, b.z) << what;
}

void expectSameScene(const Scene& a, const Scene& b)
{
    expectSameVector(a.camera.eye, b.camera.eye, "eye");
    expectSameVector(a.camera.lower_left, b.camera.lower_left, "ll");
    expectSameVector(a.camera.upper_left, b.camera.upper_left, "ul");
    expectSameVector(a.camera.lower_right, b.camera.lower_right, "lr");
    expectSameVector(a.camera.upper_right, b.camera.upper_right, "ur");
    expectSameVector(a.background, b.background, "background");
    ASSERT_EQ(a.spheres.size(), b.spheres.size());
    for (std::size_t k = 0; k < a.spheres.size(); ++k) {
        const Sphere &s = a.spheres[k], &t = b.spheres[k];
        const std::string where = "sphere " + std::to_string(k);
        expectSameVector(s.center, t.center, where);
        EXPECT_EQ(s.radius, t.radius) << where;
        expectSameVector(s.color, t.color, where);
        EXPECT_EQ(s.material.ka, t.material.ka) << where;
        EXPECT_EQ(s.material.kd, t.material.kd) << where;
        EXPECT_EQ(s.material.ks, t.material.ks) << where;
        EXPECT_EQ(s.material.ksp, t.material.ksp) << where;
        EXPECT_EQ(s.material.ksm, t.material.ksm) << where;
        expectSameVector(s.material.kr, t.material.kr, where);
    }
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (std::size_t k = 0; k < a.lights.size(); ++k) {
        ASSERT_EQ(a.lights[k].index(), b.lights[k].index()) << "light " << k;
        std::visit(
            [&](const auto& l) {
                using Kind = std::decay_t<decltype(l)>;
                const Kind& m = std::get<Kind>(b.lights[k]);
                expectSameVector(l.color, m.color, "light colour");
                if constexpr (!std::is_same_v<Kind, AmbientLight>) {
                    EXPECT_EQ(l.shadows, m.shadows) << "light " << k;
                }
                if constexpr (std::is_same_v<Kind, DirectionalLight>)
                    expectSameVector(l.direction, m.direction, "light direction");
                if constexpr (std::is_same_v<Kind, PointLight>)
                    expectSameVector(l.position, m.position, "light position");
            },
            a.lights[k]);
    }
    EXPECT_EQ(a.max_depth, b.max_depth);
}

TEST(SceneGenerators, CountsAreWhatTheyClaim)
{
    for (int n : {3, 10, 100, 1000, 10000, 100000})
        EXPECT_EQ(scenes::sphereField(n).spheres.size(), std::size_t(n)) << n;
    EXPECT_EQ(scenes::depthStack(1000).spheres.size(), 1000u);
    EXPECT_EQ(scenes::sphereflake(0).spheres.size(), 1u + 1u);
    EXPECT_EQ(scenes::sphereflake(3).spheres.size(), 820u + 1u); // plus the ground
    EXPECT_EQ(scenes::sphereflake(4).spheres.size(), 7381u + 1u);
    EXPECT_EQ(scenes::clutter(1000, kSeed).spheres.size(), 1000u + 1u);
}

TEST(SceneGenerators, EverySceneIsValid)
{
    for (const Named& n : everyScene())
        EXPECT_NO_THROW(validateScene(n.make(), n.name)) << n.name;
}

// The viewer's drag edits spheres[0], so it must be in sight: the ray towards its centre
// meets it first (too small to be sampled in a small image, in a big field), or some pixel of
// a small image shows it (its centre hidden by its children, in a sphereflake).
bool editedSphereVisible(const Scene& s)
{
    const auto centre_hit = referenceIntersect(s, s.camera.eye, s.spheres[0].center - s.camera.eye);
    if (centre_hit && centre_hit->sphere == 0)
        return true;
    for (int j = 0; j < kSmallHeight; ++j)
        for (int i = 0; i < kSmallWidth; ++i) {
            const Vec3 eye = s.camera.eye;
            const Vec3 d = referenceViewportPoint(s.camera, kSmallWidth, kSmallHeight, i, j) - eye;
            const auto hit = referenceIntersect(s, eye, d);
            if (hit && hit->sphere == 0)
                return true;
        }
    return false;
}

TEST(SceneGenerators, EditedSphereIsVisible)
{
    for (const Named& n : everyScene())
        EXPECT_TRUE(editedSphereVisible(n.make())) << n.name;
}

TEST(SceneGenerators, SameArgumentsSameScene)
{
    expectSameScene(scenes::clutter(300, kSeed), scenes::clutter(300, kSeed));
    expectSameScene(scenes::depthStack(100), scenes::depthStack(100));
    expectSameScene(scenes::sphereflake(2), scenes::sphereflake(2));
    expectSameScene(scenes::sphereField(50), scenes::sphereField(50));
}

TEST(SceneGenerators, ClutterSeedChangesTheScene)
{
    const Scene a = scenes::clutter(300, kSeed), b = scenes::clutter(300, kSeed + 1);
    EXPECT_NE(a.spheres[1].center.x, b.spheres[1].center.x);
}

TEST(SceneGenerators, FieldFillsTheView)
{
    for (int n : {100, 1000, 10000}) {
        const double share = coveredShare(scenes::sphereField(n));
        EXPECT_GT(share, 0.6) << n << " spheres cover " << share;
    }
}

TEST(SceneGenerators, FieldSpheresDoNotOverlap)
{
    const Scene s = scenes::sphereField(100);
    const double gap = length(s.spheres[1].center - s.spheres[0].center) - 2 * s.spheres[0].radius;
    EXPECT_GT(gap, 0.0);
    EXPECT_LT(gap, 0.15 * s.spheres[0].radius); // nearly touching
}

TEST(SceneGenerators, StackHidesAllButTheFrontSphere)
{
    const Scene s = scenes::depthStack(1000);
    const double share = coveredShare(s);
    EXPECT_GT(share, 0.0);
    EXPECT_LT(share, 0.05); // a few tiles of the image
    for (std::size_t k = 1; k < s.spheres.size(); ++k)
        EXPECT_LT(s.spheres[k].center.z, s.spheres[k - 1].center.z);
}

TEST(SceneGenerators, SphereflakeChildrenAreSpdBalls)
{
    const Scene s = scenes::sphereflake(1);
    ASSERT_EQ(s.spheres.size(), 1u + 9u + 1u);
    const Sphere& root = s.spheres[0];
    int above = 0, equator = 0;
    for (std::size_t k = 1; k <= 9; ++k) {
        const Sphere& child = s.spheres[k];
        EXPECT_DOUBLE_EQ(child.radius, root.radius / 3);
        EXPECT_NEAR(length(child.center - root.center), root.radius + child.radius, 1e-12);
        const double z = (child.center.z - root.center.z) / (root.radius + child.radius);
        above += z > 0.5;
        equator += std::abs(z) < 1e-9;
    }
    EXPECT_EQ(above, 3);
    EXPECT_EQ(equator, 6);
}

TEST(SceneGenerators, ClutterHasItsHardCases)
{
    const Scene s = scenes::clutter(1000, kSeed);
    int behind = 0, overlapping = 0;
    double smallest = 1e9, largest = 0;
    for (std::size_t k = 0; k + 1 < s.spheres.size(); ++k) { // all but the ground
        const Sphere& a = s.spheres[k];
        behind += a.center.z - a.radius > 0;
        smallest = std::min(smallest, a.radius);
        largest = std::max(largest, a.radius);
        if (k > 0)
            overlapping +=
                length(a.center - s.spheres[k - 1].center) < a.radius + s.spheres[k - 1].radius;
        EXPECT_GT(length(a.center - s.camera.eye), a.radius) << "the eye is inside sphere " << k;
    }
    EXPECT_GT(behind, 10);
    EXPECT_GT(overlapping, 10);
    EXPECT_GE(smallest, 1e-3);
    EXPECT_LT(smallest, 2e-3);
    EXPECT_LE(largest, 3.0);
    EXPECT_GT(largest, 2.0);
    EXPECT_GT(s.spheres.back().radius, 1e3); // the ground
}

TEST(SceneGenerators, WrittenFileLoadsBackEqual)
{
    const auto folder = test::freshTestFolder("scene_generators");
    const std::vector<Named> written = {everyScene()[2],
                                        everyScene()[7],
                                        everyScene()[8],
                                        everyScene()[10],
                                        {"as4_mirrors", scenes::as4Mirrors},
                                        {"hall_of_mirrors", scenes::hallOfMirrors}};
    for (const Named& n : written) {
        const auto path = folder / "scene.json";
        const Scene s = n.make();
        scenes::writeSceneFile(path, s, 320, 200);
        const SceneFile back = loadSceneFile(path);
        expectSameScene(back.scene, s);
        EXPECT_EQ(back.width, 320);
        EXPECT_EQ(back.height, 200);
    }
    std::filesystem::remove_all(folder);
}

} // namespace
} // namespace rc
