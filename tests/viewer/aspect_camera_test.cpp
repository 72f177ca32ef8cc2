#include "viewer/aspect_camera.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

constexpr int kReference = 512;

void expectVec(Vec3 actual, Vec3 expected)
{
    EXPECT_DOUBLE_EQ(actual.x, expected.x);
    EXPECT_DOUBLE_EQ(actual.y, expected.y);
    EXPECT_DOUBLE_EQ(actual.z, expected.z);
}

void expectSameBits(const Camera& a, const Camera& b)
{
    for (auto member : {&Camera::eye, &Camera::lower_left, &Camera::upper_left,
                        &Camera::lower_right, &Camera::upper_right}) {
        EXPECT_EQ((a.*member).x, (b.*member).x);
        EXPECT_EQ((a.*member).y, (b.*member).y);
        EXPECT_EQ((a.*member).z, (b.*member).z);
    }
}

TEST(AspectCamera, ReferenceAspectIsTheSceneCameraToTheBit)
{
    Camera odd = as4Scene().camera;
    odd.lower_left = {-0.1, -0.7, -3.3}; // a corner whose midpoint maths would round
    expectSameBits(cameraForAspect(odd, kReference, kReference, kReference, kReference), odd);
    expectSameBits(cameraForAspect(odd, kReference, kReference, 300, 300), odd);
    expectSameBits(cameraForAspect(odd, 800, 400, 400, 200), odd);
}

TEST(AspectCamera, WiderWindowWidensAboutTheCentre)
{
    const Camera c = cameraForAspect(as4Scene().camera, kReference, kReference, 768, 512);
    expectVec(c.lower_left, {-1.5, -1.0, -3.0});
    expectVec(c.lower_right, {1.5, -1.0, -3.0});
    expectVec(c.upper_left, {-1.5, 1.0, -3.0});
    expectVec(c.upper_right, {1.5, 1.0, -3.0});
    expectVec(c.eye, {0, 0, 0});
}

TEST(AspectCamera, TallerWindowNarrows)
{
    const Camera c = cameraForAspect(as4Scene().camera, kReference, kReference, 256, 512);
    expectVec(c.lower_left, {-0.5, -1.0, -3.0});
    expectVec(c.upper_right, {0.5, 1.0, -3.0});
}

TEST(AspectCamera, KeepsTheReferencePixelShape)
{
    // A 2:1 reference stays 2:1 per unit of viewport: a 1:1 window halves the width.
    const Camera c = cameraForAspect(as4Scene().camera, 1024, 512, 512, 512);
    expectVec(c.lower_left, {-0.5, -1.0, -3.0});
    expectVec(c.lower_right, {0.5, -1.0, -3.0});
}

TEST(AspectCamera, SameAspect)
{
    EXPECT_TRUE(sameAspect(512, 512, 100, 100));
    EXPECT_TRUE(sameAspect(800, 600, 400, 300));
    EXPECT_FALSE(sameAspect(800, 600, 400, 301));
    EXPECT_TRUE(sameAspect(16384, 16383, 16384, 16383)); // no int overflow
}

} // namespace
} // namespace rc
