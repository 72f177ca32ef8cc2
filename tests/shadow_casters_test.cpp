// Each light's shadow casters (host/accel/shadow_casters.h) against what the math says: every
// sphere that meets a segment from a point of another sphere to a point light, or a ray from
// it towards a directional light, is listed for that light; a sphere that can hide nothing
// is not; a light without shadows lists none. The kernels' use of them is checked by
// kernel_bvh_test, whose loop programs walk these lists and whose BVH programs do not.
#include "host/accel/shadow_casters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace rc {
namespace {

constexpr double kFarAway = 1e9; // a directional light's segment, as long as no scene here

// Whether sphere s meets the segment from a to b.
bool meetsSegment(const Sphere& s, Vec3 a, Vec3 b)
{
    const Vec3 d = b - a;
    const double t = std::clamp(dot(s.center - a, d) / dot(d, d), 0.0, 1.0);
    const Vec3 nearest = a + t * d - s.center;
    return dot(nearest, nearest) < s.radius * s.radius;
}

bool lists(const ShadowCasters& c, std::size_t light, std::uint32_t sphere)
{
    const auto begin = c.spheres.begin() + c.offsets[light];
    const auto end = c.spheres.begin() + c.offsets[light + 1];
    return std::find(begin, end, sphere) != end;
}

Scene threeInARow(Light light)
{
    Scene s;
    s.spheres = {{{0, 0, 0}, 1, {1, 1, 1}, {}},  // lit from +x
                 {{4, 0, 0}, 1, {1, 1, 1}, {}},  // between it and the light
                 {{0, 9, 0}, 1, {1, 1, 1}, {}}}; // far off to the side
    s.lights = {std::move(light)};
    return s;
}

TEST(ShadowCasters, ASphereBetweenAnotherAndAPointLightIsListedOneBesideIsNot)
{
    const ShadowCasters c = findShadowCasters(threeInARow(PointLight{{8, 0, 0}, {1, 1, 1}, true}));
    ASSERT_EQ(c.offsets.size(), 2u);
    EXPECT_FALSE(lists(c, 0, 0)); // nothing lies between the light and the others' points
    EXPECT_TRUE(lists(c, 0, 1));
    EXPECT_FALSE(lists(c, 0, 2));
}

TEST(ShadowCasters, ADirectionalLightsCastersLieTowardsIt)
{
    // photons travel along -x: the light is towards +x
    const ShadowCasters towards =
        findShadowCasters(threeInARow(DirectionalLight{{-1, 0, 0}, {1, 1, 1}, true}));
    EXPECT_TRUE(lists(towards, 0, 1));
    EXPECT_FALSE(lists(towards, 0, 0));
    EXPECT_FALSE(lists(towards, 0, 2));
    // from +y: sphere 3 now hides sphere 1's top, and nothing else hides anything
    const ShadowCasters above =
        findShadowCasters(threeInARow(DirectionalLight{{0, -1, 0}, {1, 1, 1}, true}));
    EXPECT_TRUE(lists(above, 0, 2));
    EXPECT_FALSE(lists(above, 0, 0));
    EXPECT_FALSE(lists(above, 0, 1));
}

TEST(ShadowCasters, ALightWithoutShadowsListsNoneAndTheKernelsOrderIsKept)
{
    Scene s = threeInARow(PointLight{{8, 0, 0}, {1, 1, 1}, false});
    s.lights.push_back(AmbientLight{{1, 1, 1}});
    s.lights.push_back(DirectionalLight{{-1, 0, 0}, {1, 1, 1}, true});
    const ShadowCasters c = findShadowCasters(s);
    ASSERT_EQ(c.offsets.size(), 3u); // the directional light first, then the point light
    EXPECT_TRUE(lists(c, 0, 1));
    EXPECT_EQ(c.offsets[1], c.offsets[2]);
}

// In the AS4 scene only sphere 1 can hide a light from another sphere, the directional one
// from part of sphere 2; the point light's segments from sphere 2 pass sphere 1 by (a
// capsule about them would not tell).
TEST(ShadowCasters, TheAs4ScenesOnlyCasterIsSphere1TowardsTheDirectionalLight)
{
    Scene s = as4Scene();
    for (Light& light : s.lights) {
        if (auto* d = std::get_if<DirectionalLight>(&light))
            d->shadows = true;
        if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = true;
    }
    const ShadowCasters c = findShadowCasters(s);
    ASSERT_EQ(c.offsets.size(), 3u);
    EXPECT_EQ(c.spheres, std::vector<std::uint32_t>{0});
    EXPECT_EQ(c.offsets[1], 1u);
}

TEST(ShadowCasters, ALightInsideASphereListsIt)
{
    const ShadowCasters c =
        findShadowCasters(threeInARow(PointLight{{0, 9.5, 0}, {1, 1, 1}, true}));
    EXPECT_TRUE(lists(c, 0, 2));
}

// The kernel holds centres in float at their own coordinates, so far from the origin a
// sphere that passes a hull by what float rounds away there is listed; at the origin not.
TEST(ShadowCasters, FarFromTheOriginTheSlackGrowsWithTheCoordinates)
{
    constexpr double kMiss = 2e-3; // beyond the slack at the origin, within float at 1e4
    const auto casters = [](Vec3 at) {
        Scene s;
        s.spheres = {{at, 1, {1, 1, 1}, {}}, {at + Vec3{5, 2 + kMiss, 0}, 1, {1, 1, 1}, {}}};
        s.lights = {DirectionalLight{{-1, 0, 0}, {1, 1, 1}, true}};
        return findShadowCasters(s);
    };
    EXPECT_TRUE(casters({0, 0, 0}).spheres.empty());
    const std::vector<std::uint32_t> far = casters({1e4, 1e4, 1e4}).spheres;
    EXPECT_NE(std::find(far.begin(), far.end(), 1u), far.end());
}

TEST(ShadowCasters, BeyondThePairsTestedEveryShadowingLightListsEverySphere)
{
    Scene s;
    for (std::size_t k = 0; k <= kMostCasterTestSpheres; ++k)
        s.spheres.push_back({{double(k) * 10, 0, 0}, 1, {1, 1, 1}, {}});
    s.lights = {PointLight{{0, 100, 0}, {1, 1, 1}, true}};
    const ShadowCasters c = findShadowCasters(s);
    EXPECT_EQ(c.spheres.size(), s.spheres.size());
}

// Random scenes of small and huge spheres: for random points on each sphere, every other
// sphere that meets the segment to a light is in that light's list.
TEST(ShadowCasters, EverySphereOnASegmentFromAnotherToALightIsListed)
{
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> coord(-10, 10), unit(-1, 1), log_radius(-3, 1);
    int blockers_seen = 0;
    for (int scene_index = 0; scene_index < 40; ++scene_index) {
        Scene s;
        for (int k = 0; k < 12; ++k)
            s.spheres.push_back({{coord(rng), coord(rng), coord(rng)},
                                 std::pow(10.0, log_radius(rng)),
                                 {1, 1, 1},
                                 {}});
        const Vec3 towards = normalize({unit(rng), unit(rng), unit(rng)});
        const Vec3 point_light{coord(rng), coord(rng), coord(rng)};
        s.lights = {DirectionalLight{-towards, {1, 1, 1}, true},
                    PointLight{point_light, {1, 1, 1}, true}};
        const ShadowCasters c = findShadowCasters(s);
        const Vec3 ends[] = {kFarAway * towards, point_light};
        for (std::size_t i = 0; i < s.spheres.size(); ++i)
            for (int sample = 0; sample < 200; ++sample) {
                const Vec3 p = s.spheres[i].center +
                               s.spheres[i].radius * normalize({unit(rng), unit(rng), unit(rng)});
                for (std::size_t light = 0; light < 2; ++light) {
                    const Vec3 end = light == 0 ? p + ends[0] : ends[1];
                    for (std::size_t j = 0; j < s.spheres.size(); ++j) {
                        if (j == i || !meetsSegment(s.spheres[j], p, end))
                            continue;
                        ++blockers_seen;
                        ASSERT_TRUE(lists(c, light, std::uint32_t(j)))
                            << "scene " << scene_index << ", sphere " << j << " hides light "
                            << light << " from sphere " << i;
                    }
                }
            }
    }
    EXPECT_GT(blockers_seen, 100); // the scenes do have shadows
}

} // namespace
} // namespace rc
