// The scenes of shadows and mirrors (bench/raytrace_scenes.h): valid, asking for what
// they are named after, and, seen through the reference, showing it: shadows only take
// light away from the AS4 image, and mirrors only add to the shadowed one.
#include "bench/raytrace_scenes.h"
#include "host/reference/reference.h"

#include <gtest/gtest.h>

#include <utility>
#include <variant>

namespace rc {
namespace {

constexpr int kSize = 128;

// How many pixels of `a` are darker than `b`'s in some channel, and brighter in some.
struct Change {
    int darker = 0, brighter = 0;
};

Change changeFrom(const Image& b, const Image& a)
{
    Change c;
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i)
            for (int ch = 0; ch < 3; ++ch) {
                c.darker += a.pixel(i, j)[ch] < b.pixel(i, j)[ch];
                c.brighter += a.pixel(i, j)[ch] > b.pixel(i, j)[ch];
            }
    return c;
}

TEST(RaytraceScenes, EachIsValidAndAsksForWhatItIsNamedAfter)
{
    for (const Scene& s : {scenes::as4Shadows(), scenes::as4Mirrors(), scenes::hallOfMirrors()}) {
        EXPECT_NO_THROW(validateScene(s, "generated"));
        EXPECT_TRUE(castsShadows(s));
    }
    EXPECT_FALSE(reflects(scenes::as4Shadows()));
    EXPECT_TRUE(reflects(scenes::as4Mirrors()));
    EXPECT_EQ(scenes::as4Mirrors().max_depth, 5);
    EXPECT_EQ(scenes::hallOfMirrors().max_depth, 16);
}

TEST(RaytraceScenes, ShadowsDarkenAs4AndMirrorsBrightenItsShadowedImage)
{
    const Image plain = renderReference(as4Scene(), kSize, kSize);
    const Image shadowed = renderReference(scenes::as4Shadows(), kSize, kSize);
    const Image mirrored = renderReference(scenes::as4Mirrors(), kSize, kSize);
    const Change shadows = changeFrom(plain, shadowed);
    EXPECT_GT(shadows.darker, 100); // each sphere's far side loses its literal highlight
    EXPECT_EQ(shadows.brighter, 0);
    const Change mirrors = changeFrom(shadowed, mirrored);
    EXPECT_GT(mirrors.brighter, 100); // the background is black: only other spheres show
    EXPECT_EQ(mirrors.darker, 0);
}

// In the hall, the small green sphere between the mirrors shows in each of them: pixels
// of the mirrors gain green that they lack without reflections.
TEST(RaytraceScenes, TheHallRepeatsTheSphereBetweenItsMirrors)
{
    Scene hall = scenes::hallOfMirrors();
    const Image mirrored = renderReference(hall, kSize, kSize);
    hall.max_depth = 0;
    const Image flat = renderReference(hall, kSize, kSize);
    constexpr int kGain = 10;
    int greener = 0;
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i)
            greener += mirrored.pixel(i, j)[1] > flat.pixel(i, j)[1] + kGain;
    EXPECT_GT(greener, 20);
}

// The field's shadows come from the lights asked for; withoutTracing leaves a scene that
// renders as the raycaster's, and the same scene as before otherwise.
TEST(RaytraceScenes, TheShadowedFieldAndTheUntracedSceneAskForWhatTheySay)
{
    const auto shadowing = [](const Scene& s) {
        int directional = 0, point = 0;
        for (const Light& l : s.lights) {
            if (const auto* d = std::get_if<DirectionalLight>(&l))
                directional += d->shadows;
            if (const auto* p = std::get_if<PointLight>(&l))
                point += p->shadows;
        }
        return std::pair{directional, point};
    };
    EXPECT_EQ(shadowing(scenes::shadowedField(100, true)), std::pair(1, 1));
    EXPECT_EQ(shadowing(scenes::shadowedField(100, false)), std::pair(0, 1));
    const Scene flake = scenes::whittedSphereflake(1);
    const Scene plain = scenes::withoutTracing(flake);
    EXPECT_FALSE(castsShadows(plain));
    EXPECT_FALSE(reflects(plain));
    ASSERT_EQ(plain.spheres.size(), flake.spheres.size());
    EXPECT_EQ(plain.spheres[0].center.x, flake.spheres[0].center.x);
    EXPECT_EQ(plain.spheres[0].radius, flake.spheres[0].radius);
    EXPECT_EQ(plain.lights.size(), flake.lights.size());
    const Image traced = renderReference(flake, kSize, kSize);
    const Image untraced = renderReference(plain, kSize, kSize);
    const Change c = changeFrom(untraced, traced);
    EXPECT_GT(c.darker + c.brighter, 100);
}

} // namespace
} // namespace rc
