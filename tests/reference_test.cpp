// The oracle checked against pixels worked out by hand from the formulas, so that the
// kernel is not judged by a reference that is itself wrong.
#include "host/reference/reference.h"
#include "host/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rc {
namespace {

constexpr double kExact = 1e-12;

// A 1x1 image of a scene whose only sphere sits on the axis: the single pixel centre is
// u = v = 0.5, P = (0,0,-3), so the ray is d = (0,0,-3) from e = 0.
//   sphere c = (0,0,-10), R = 1: e - c = (0,0,10), d.(e-c) = -30, d.d = 9,
//   disc = 900 - 9 (100 - 1) = 9, t = (30 - 3) / 9 = 3, p = (0,0,-9), n = (0,0,1), v = (0,0,1).
// Material: sphere 3's (chalky): C (0.5,0.9,0.4), ka .5 kd .5 ks .3 ksp 4 ksm .5,
// so S = .5 C + .5 = (0.75, 0.95, 0.7). Lights: the AS4 three.
Scene onAxisScene(double ksp)
{
    Scene s = as4Scene();
    Sphere chalky = s.spheres[2];
    chalky.center = {0, 0, -10};
    chalky.radius = 1;
    chalky.material.ksp = ksp;
    s.spheres = {chalky};
    return s;
}

TEST(ReferenceByHand, OnAxisHitWithAs4Lights)
{
    // ambient  ka C A = .5 (.5*.5, .9*.2, .4*.2)             = (0.125, 0.09, 0.04)
    // directional d = (.5,.5,-.5): l = (-1,-1,1)/sqrt3, l.n = 1/sqrt3,
    //   r = -l + 2 (l.n) n = (1,1,1)/sqrt3, r.v = 1/sqrt3
    //   diffuse  kd C I l.n = .5 (.2, .72, .48) / sqrt3
    //   specular ks S I (r.v)^4 = .3 (.3, .76, .84) / 9     = (0.01, 0.0253333, 0.028)
    // point (0,0,-14): l = (0,0,-1), l.n = -1 -> no diffuse; r = (0,0,-1), r.v = -1 -> 0
    const double s3 = std::sqrt(3.0);
    const Rgb expected{0.125 + 0.1 / s3 + 0.01, 0.09 + 0.36 / s3 + 0.76 * 0.3 / 9,
                       0.04 + 0.24 / s3 + 0.84 * 0.3 / 9};
    const Rgb got = referenceColor(onAxisScene(4), 1, 1, 0, 0);
    EXPECT_NEAR(got.x, expected.x, kExact);
    EXPECT_NEAR(got.y, expected.y, kExact);
    EXPECT_NEAR(got.z, expected.z, kExact);

    // (0.192735, 0.323179, 0.206564) * 255 = (49.15, 82.41, 52.67)
    const Image image = renderReference(onAxisScene(4), 1, 1);
    EXPECT_EQ(image.pixel(0, 0)[0], 49);
    EXPECT_EQ(image.pixel(0, 0)[1], 82);
    EXPECT_EQ(image.pixel(0, 0)[2], 53);
    EXPECT_EQ(image.pixel(0, 0)[3], 255);
}

TEST(ReferenceByHand, ZeroExponentMakesEverySpecularTermOne)
{
    // ksp = 0: max(r.v, 0)^0 = 1 for both lights, even the one behind (r.v = -1, 0^0 = 1).
    //   directional ks S I = .3 (.3, .76, .84)         = (0.09, 0.228, 0.252)
    //   point       ks S I = .3 (1.0425, .19, .14)     = (0.31275, 0.057, 0.042)
    const double s3 = std::sqrt(3.0);
    const Rgb expected{0.125 + 0.1 / s3 + 0.09 + 0.31275, 0.09 + 0.36 / s3 + 0.228 + 0.057,
                       0.04 + 0.24 / s3 + 0.252 + 0.042};
    const Rgb got = referenceColor(onAxisScene(0), 1, 1, 0, 0);
    EXPECT_NEAR(got.x, expected.x, kExact);
    EXPECT_NEAR(got.y, expected.y, kExact);
    EXPECT_NEAR(got.z, expected.z, kExact);
}

TEST(ReferenceByHand, EyeInsideSphereSeesTheFarSide)
{
    // Eye at the centre of a sphere of radius 2: t = 2/|d| along d, the far root; the
    // normal points away from the eye, n = d/|d|, v = -n, so n.v = -1.
    Scene s = onAxisScene(4);
    s.spheres[0].center = {0, 0, 0};
    s.spheres[0].radius = 2;
    const auto hit = referenceIntersect(s, {0, 0, 0}, {0, 0, -3});
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->t, 2.0 / 3.0, kExact);
}

TEST(ReferenceByHand, SpheresBehindTheEyeAreNotSeen)
{
    Scene s = onAxisScene(4);
    s.spheres[0].center = {0, 0, 10};
    EXPECT_FALSE(referenceIntersect(s, {0, 0, 0}, {0, 0, -3}).has_value());
}

TEST(ReferenceByHand, NearestOfTwoSpheresWins)
{
    Scene s = onAxisScene(4);
    Sphere nearer = s.spheres[0];
    nearer.center = {0, 0, -5};
    nearer.radius = 0.5;
    s.spheres.push_back(nearer); // index 1, in front of index 0
    const auto hit = referenceIntersect(s, {0, 0, 0}, {0, 0, -3});
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->sphere, 1u);
    EXPECT_NEAR(hit->t, 4.5 / 3.0, kExact);
}

TEST(ReferenceByHand, PixelCentresFollowSpecNotes)
{
    // 4x2 image: pixel (0,0) is u = 1/8, v = 1/4; pixel (3,1) is u = 7/8, v = 3/4.
    const Camera c = as4Scene().camera;
    const Vec3 p00 = referenceViewportPoint(c, 4, 2, 0, 0);
    EXPECT_NEAR(p00.x, -1 + 2.0 / 8, kExact);
    EXPECT_NEAR(p00.y, -1 + 2.0 / 4, kExact);
    EXPECT_NEAR(p00.z, -3, kExact);
    const Vec3 p31 = referenceViewportPoint(c, 4, 2, 3, 1);
    EXPECT_NEAR(p31.x, -1 + 14.0 / 8, kExact);
    EXPECT_NEAR(p31.y, -1 + 6.0 / 4, kExact);
}

TEST(ReferenceDefaultScene, MissesAreBlackAndCoverageIsAsDocumented)
{
    // docs/spec.md, "The default scene": about 24.6% of the default 512x512 image is covered.
    const Scene scene = as4Scene();
    const Image image = renderReference(scene, kAs4ImageSize, kAs4ImageSize);
    int covered = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            const Vec3 d = referenceViewportPoint(scene.camera, image.width, image.height, i, j);
            if (referenceIntersect(scene, scene.camera.eye, d)) {
                ++covered;
            } else {
                const std::uint8_t* p = image.pixel(i, j);
                ASSERT_EQ(p[0] | p[1] | p[2], 0) << "miss at " << i << "," << j << " not black";
            }
        }
    EXPECT_NEAR(double(covered) / (image.width * image.height), 0.246, 0.0015);
}

TEST(ReferenceChannels, ClampAndRound)
{
    EXPECT_EQ(referenceChannelByte(-0.5), 0);
    EXPECT_EQ(referenceChannelByte(0.0), 0);
    EXPECT_EQ(referenceChannelByte(1.0), 255);
    EXPECT_EQ(referenceChannelByte(3.0), 255);
    EXPECT_EQ(referenceChannelByte(0.5), 128); // 127.5 rounds away from zero
    EXPECT_EQ(referenceChannelByte(0.2 / 255), 0);
}

} // namespace
} // namespace rc
