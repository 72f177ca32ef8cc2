// The point lights' cell lists (host/accel/light_lists.h) against what the math says: every
// sphere that meets a segment from the light to a point lies in the list of the cell of
// that point's direction from the light (the kernel's rule, written again here in double),
// no farther in it than the point; the lists are sorted; a light that casts no shadows, or
// whose lists would pass the budget, has none. The kernels' use of them is
// kernel_light_lists_test's.
#include "host/accel/light_lists.h"
#include "host/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace rc {
namespace {

constexpr int kCells = 16;

// kernels/light_lists.cl's light_cell, in double.
std::size_t cellOf(Vec3 d, int n)
{
    const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    const bool on_x = ax >= ay && ax >= az, on_y = !on_x && ay >= az;
    const double major = on_x ? ax : on_y ? ay : az;
    const double u = on_x ? d.y : d.x, v = on_x || on_y ? d.z : d.y;
    const double sign = on_x ? d.x : on_y ? d.y : d.z;
    const int face = (on_x ? 0 : on_y ? 2 : 4) + (sign < 0 ? 1 : 0);
    const auto column = [n](double s) {
        return std::clamp(int(std::floor((s + 1) * 0.5 * n)), 0, n - 1);
    };
    return (std::size_t(face) * n + column(v / major)) * n + column(u / major);
}

// Whether sphere s meets the open segment (a, b).
bool meetsSegment(const Sphere& s, Vec3 a, Vec3 b)
{
    const Vec3 d = b - a;
    const double len2 = dot(d, d);
    const double t = std::clamp(dot(s.center - a, d) / len2, 0.0, 1.0);
    const Vec3 nearest = a + t * d - s.center;
    return dot(nearest, nearest) < s.radius * s.radius;
}

Scene sceneWithLight(Vec3 light, bool shadows = true)
{
    Scene s = as4Scene();
    s.lights = {PointLight{light, {1, 1, 1}, shadows}};
    s.spheres.clear();
    return s;
}

// Point light k's cells a side (0: no lists) and where its offsets start.
std::uint32_t cellsOf(const LightLists& lists, std::size_t k)
{
    return lists.offsets[kLightHeaderWords * k];
}

std::uint32_t startOf(const LightLists& lists, std::size_t k)
{
    return lists.offsets[kLightHeaderWords * k + 1];
}

// Every sphere that meets a segment from the light to `p` is listed in p's cell, with a
// nearest distance no greater than |p - light|.
void expectListsHold(const Scene& scene, const LightLists& lists, Vec3 light, Vec3 p)
{
    const int n = int(cellsOf(lists, 0)); // the scene's only point light
    ASSERT_GT(n, 0) << "the light has no lists";
    const std::size_t cell = startOf(lists, 0) + cellOf(p - light, n);
    const std::uint32_t begin = lists.offsets[cell], end = lists.offsets[cell + 1];
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        if (!meetsSegment(scene.spheres[k], light, p))
            continue;
        bool listed = false;
        for (std::uint32_t j = begin; j < end; ++j)
            if (lists.entries[j].sphere == k) {
                listed = true;
                EXPECT_LE(double(lists.entries[j].nearest_t), length(p - light));
            }
        EXPECT_TRUE(listed) << "sphere " << k << " meets the segment to (" << p.x << ", " << p.y
                            << ", " << p.z << ") but is not in cell " << cell;
    }
}

TEST(LightLists, EverySphereOnASegmentIsInItsCell)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1, 1);
    const Vec3 light{0.3, -0.2, 0.1};
    Scene scene = sceneWithLight(light);
    for (int k = 0; k < 300; ++k) // radii over three orders of magnitude, some near the light
        scene.spheres.push_back({{6 * unit(rng), 6 * unit(rng), 6 * unit(rng)},
                                 std::pow(10.0, -3 + 3 * (unit(rng) + 1) / 2),
                                 {1, 1, 1},
                                 {}});
    const LightLists lists = buildLightLists(scene, SIZE_MAX, kCells);
    ASSERT_EQ(cellsOf(lists, 0), std::uint32_t(kCells));
    ASSERT_EQ(lists.offsets.size(), kLightHeaderWords + lightCellsPerLight(kCells) + 1);
    for (int i = 0; i < 20000; ++i)
        expectListsHold(scene, lists, light,
                        light + Vec3{8 * unit(rng), 8 * unit(rng), 8 * unit(rng)});
}

// Points whose direction from the light lies on the cube's edges and corners, where the
// kernel's face is a tie between two or three components.
TEST(LightLists, DirectionsOnTheCubesEdgesAndCorners)
{
    const Vec3 light{0, 0, 0};
    Scene scene = sceneWithLight(light);
    const double a = 3;
    for (Vec3 c : {Vec3{a, a, a}, Vec3{-a, a, 0}, Vec3{a, 0, -a}, Vec3{0, -a, -a}, Vec3{a, -a, a}})
        scene.spheres.push_back({c, 0.01, {1, 1, 1}, {}});
    const LightLists lists = buildLightLists(scene, SIZE_MAX, kCells);
    for (const Sphere& s : scene.spheres)
        for (double beyond : {1.5, 2.0, 10.0})
            expectListsHold(scene, lists, light, beyond * s.center);
}

// A light inside a sphere, on one's surface, and spheres behind it: each listed where a
// segment can meet it.
TEST(LightLists, LightsInsideOnAndBesideSpheres)
{
    const Vec3 light{1, 2, 3};
    Scene scene = sceneWithLight(light);
    scene.spheres.push_back({light + Vec3{0.1, 0, 0}, 1, {1, 1, 1}, {}});   // around it
    scene.spheres.push_back({light + Vec3{0, 0.5, 0}, 0.5, {1, 1, 1}, {}}); // on its surface
    scene.spheres.push_back({light + Vec3{0, 0, -4}, 0.3, {1, 1, 1}, {}});
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> unit(-1, 1);
    // small ones about, so that the budget holds the two that fill every cell
    for (int k = 0; k < 200; ++k)
        scene.spheres.push_back(
            {light + Vec3{5 * unit(rng), 5 * unit(rng), 5 * unit(rng)}, 0.05, {1, 1, 1}, {}});
    const LightLists lists = buildLightLists(scene, SIZE_MAX, kCells);
    ASSERT_EQ(cellsOf(lists, 0), std::uint32_t(kCells));
    for (int i = 0; i < 5000; ++i)
        expectListsHold(scene, lists, light,
                        light + Vec3{6 * unit(rng), 6 * unit(rng), 6 * unit(rng)});
    // the sphere around the light is in every cell
    for (std::size_t c = startOf(lists, 0); c + 1 < lists.offsets.size(); ++c)
        EXPECT_GE(lists.offsets[c + 1] - lists.offsets[c], 1u) << "cell " << c;
}

TEST(LightLists, EachCellAscendsByDistanceThenIndex)
{
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> unit(-1, 1);
    Scene scene = sceneWithLight({0, 0, 0});
    for (int k = 0; k < 200; ++k)
        scene.spheres.push_back(
            {{5 * unit(rng), 5 * unit(rng), 5 * unit(rng)}, 0.5, {1, 1, 1}, {}});
    const LightLists lists = buildLightLists(scene, SIZE_MAX, kCells);
    for (std::size_t c = startOf(lists, 0); c + 1 < lists.offsets.size(); ++c)
        for (std::uint32_t j = lists.offsets[c] + 1; j < lists.offsets[c + 1]; ++j) {
            const rc_tile_entry& a = lists.entries[j - 1];
            const rc_tile_entry& b = lists.entries[j];
            EXPECT_TRUE(a.nearest_t < b.nearest_t ||
                        (a.nearest_t == b.nearest_t && a.sphere < b.sphere))
                << "cell " << c << ", entry " << j;
        }
}

// The kernel meets the scene at float positions; an entry's nearest distance lies below
// its sphere's nearest distance from the light between those, also near a far light, where
// rounding moves a small sphere's distance by more than its size (light_list_occluded takes
// it as a bound when it tests from the light's end).
TEST(LightLists, NearestDistancesHoldAtTheKernelsFloatPositions)
{
    const auto rounded = [](Vec3 v) { return Vec3{float(v.x), float(v.y), float(v.z)}; };
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> unit(-1, 1);
    const Vec3 light{1.3e5 + 0.3, -7.1e4 + 0.7, 2.2e5 + 0.1};
    Scene scene = sceneWithLight(light);
    for (int k = 0; k < 300; ++k) {
        const double size = std::pow(10.0, -3 + 2 * (unit(rng) + 1)); // 1e-3 to 10
        const Vec3 offset{size * unit(rng), size * unit(rng), size * unit(rng)};
        scene.spheres.push_back({light + 3 * offset, size / 4, {1, 1, 1}, {}});
    }
    const LightLists lists = buildLightLists(scene, SIZE_MAX, kCells);
    ASSERT_EQ(cellsOf(lists, 0), std::uint32_t(kCells));
    for (std::size_t j = 0; j < lists.entries.size(); ++j) {
        const Sphere& s = scene.spheres[lists.entries[j].sphere];
        const double nearest = length(rounded(s.center) - rounded(light)) - float(s.radius);
        EXPECT_LE(double(lists.entries[j].nearest_t), std::max(nearest, 0.0))
            << "sphere " << lists.entries[j].sphere;
    }
}

// A light that casts no shadows has no lists; one whose lists would pass the budget at
// its finest map takes a coarser one (here its spheres are all around the light, so each
// fills every cell, and only the coarsest map holds them); one that no map holds, none;
// a light outside them all keeps the finest.
TEST(LightLists, EachLightTakesTheFinestMapItsBudgetHolds)
{
    const Vec3 centre{0, 0, 0};
    Scene scene = sceneWithLight(centre, false);
    scene.lights.push_back(PointLight{{500, 0, 0}, {1, 1, 1}, true});
    scene.lights.push_back(PointLight{centre, {1, 1, 1}, true});
    for (int k = 0; k < 40; ++k) // 40 x 6 x 8^2 entries at 8 a side, within 6 x 8^2 + 64 x 40
        scene.spheres.push_back({{0, 0, 0.01 * k}, 10.0 + k, {1, 1, 1}, {}});
    const LightLists lists = buildLightLists(scene, SIZE_MAX, 64);
    EXPECT_EQ(cellsOf(lists, 0), 0u);
    EXPECT_EQ(cellsOf(lists, 1), 64u);
    EXPECT_EQ(cellsOf(lists, 2), 0u) << "at 8 a side: 15,360 entries, budget 2,944";
    // small spheres far off, a few cells each: now 15,360 and under 1,200 more entries
    // at 8 a side, within 6 x 8^2 + 64 x 340 = 22,144; still more than 64 or 32 a side allow
    for (int k = 0; k < 300; ++k)
        scene.spheres.push_back({{-20.0 - k, 0, 0}, 0.1, {1, 1, 1}, {}});
    const LightLists coarser = buildLightLists(scene, SIZE_MAX, 64);
    EXPECT_EQ(cellsOf(coarser, 2), std::uint32_t(kFewestLightCells));
}

// Lists beyond the bytes allowed are not made: the light keeps the other query.
TEST(LightLists, ListsBeyondTheBytesAllowedAreNotMade)
{
    Scene scene = sceneWithLight({0, 0, 0});
    for (int k = 0; k < 10; ++k)
        scene.spheres.push_back({{3.0 + k, 0, 0}, 0.5, {1, 1, 1}, {}});
    const LightLists all = buildLightLists(scene, SIZE_MAX, kFewestLightCells);
    ASSERT_EQ(cellsOf(all, 0), std::uint32_t(kFewestLightCells));
    const std::size_t bytes = all.entries.size() * sizeof(rc_tile_entry);
    EXPECT_EQ(cellsOf(buildLightLists(scene, bytes, kFewestLightCells), 0),
              std::uint32_t(kFewestLightCells));
    const LightLists none = buildLightLists(scene, bytes - 1, kFewestLightCells);
    EXPECT_EQ(cellsOf(none, 0), 0u);
    EXPECT_TRUE(none.entries.empty());
}

TEST(LightLists, TheFinestMapFollowsTheSphereCount)
{
    EXPECT_EQ(finestLightCells(1), kFewestLightCells);
    EXPECT_EQ(finestLightCells(7381), 128); // sqrt: 86
    EXPECT_EQ(finestLightCells(1000000), kMostLightCells);
    EXPECT_THROW(buildLightLists(sceneWithLight({0, 0, 0}), SIZE_MAX, 48), UsageError);
    EXPECT_THROW(buildLightLists(sceneWithLight({0, 0, 0}), SIZE_MAX, 4), UsageError);
}

} // namespace
} // namespace rc
