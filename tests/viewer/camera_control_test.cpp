// The window's camera moves (viewer/camera_control.h) on the AS4 scene: an orbit drag turns
// the view and the same drag back undoes it; a pan keeps the surface under the cursor at the
// press under the cursor; the wheel and the keys move by their shares of the distance to the
// view's target; `r` gives the starting camera to the bit; a dolly through a sphere's centre
// and many moves in a row stay finite and keep the viewport's shape.
#include "viewer/camera_control.h"

#include "host/reference/reference.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace rc {
namespace {

const Size kWindow{512, 512}; // the AS4 scene's own size

void expectNear(Vec3 a, Vec3 b, double tolerance)
{
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

bool sameBits(const Camera& a, const Camera& b)
{
    const auto same = [](Vec3 p, Vec3 q) { return p.x == q.x && p.y == q.y && p.z == q.z; };
    return same(a.eye, b.eye) && same(a.lower_left, b.lower_left) &&
           same(a.upper_left, b.upper_left) && same(a.lower_right, b.lower_right) &&
           same(a.upper_right, b.upper_right);
}

// Where `p` shows in the window: the eye's ray through it meets the viewport's plane.
std::array<double, 2> windowPointOf(const Camera& c, Vec3 p)
{
    const Vec3 across = c.lower_right - c.lower_left, up = c.upper_left - c.lower_left;
    const Vec3 normal = cross(across, up);
    const double t = dot(c.lower_left - c.eye, normal) / dot(p - c.eye, normal);
    const Vec3 on_plane = c.eye + t * (p - c.eye) - c.lower_left;
    const double u = dot(on_plane, across) / dot(across, across);
    const double v = dot(on_plane, up) / dot(up, up);
    return {u * kWindow.width, (1 - v) * kWindow.height};
}

// The window point over sphere 3 (the small green one, at (1.5, -1.5, -10)).
std::array<double, 2> overSphere3(const Camera& c)
{
    return windowPointOf(c, {1.5, -1.5, -10});
}

TEST(CameraControl, AnOrbitDragTurnsTheViewAndTheSameDragBackUndoesIt)
{
    const Scene scene = as4Scene();
    CameraControl control(scene, kWindow);
    const auto [x, y] = overSphere3(scene.camera);
    control.press(CameraDrag::Orbit, x, y, kWindow);
    ASSERT_TRUE(control.moveTo(x + 40, y, kWindow));
    EXPECT_LT(control.camera().eye.x, 0) << "a drag to the right carries the eye left";
    EXPECT_FALSE(control.moveTo(x + 40, y, kWindow)) << "no motion, no move";
    control.moveTo(x + 40, y + 30, kWindow);
    EXPECT_GT(control.camera().eye.y, 0) << "a drag down carries the eye up";
    control.moveTo(x + 40, y, kWindow);
    control.moveTo(x, y, kWindow);
    control.release();
    // back along the same path: the same camera
    expectNear(control.camera().eye, scene.camera.eye, 1e-12);
    expectNear(control.camera().upper_right, scene.camera.upper_right, 1e-12);
    EXPECT_FALSE(control.moveTo(x + 10, y, kWindow)) << "released";
}

// A left press and release without motion is a click: it names the sphere under it, and
// moves nothing. A drag (even one back to where it started), a pan, or a click on the
// background names none.
TEST(CameraControl, AClickWithoutMotionNamesTheSphereUnderIt)
{
    const Scene scene = as4Scene();
    CameraControl control(scene, kWindow);
    const auto [x, y] = overSphere3(scene.camera);
    control.press(CameraDrag::Orbit, x, y, kWindow);
    EXPECT_FALSE(control.moveTo(x, y, kWindow));
    EXPECT_EQ(control.release(), std::optional<std::size_t>(2));
    EXPECT_TRUE(sameBits(control.camera(), scene.camera));

    const auto [x1, y1] = windowPointOf(scene.camera, {-2.5, -1.5, -17}); // sphere 1's centre
    control.press(CameraDrag::Orbit, x1, y1, kWindow);
    EXPECT_EQ(control.release(), std::optional<std::size_t>(0));

    control.press(CameraDrag::Orbit, x, y, kWindow);
    control.moveTo(x + 5, y, kWindow);
    control.moveTo(x, y, kWindow);
    EXPECT_EQ(control.release(), std::nullopt) << "a drag back to its start";
    control.goHome();
    control.press(CameraDrag::Pan, x, y, kWindow);
    EXPECT_EQ(control.release(), std::nullopt) << "a pan's press";
    control.press(CameraDrag::Orbit, 5, 5, kWindow); // the top left corner: background
    EXPECT_EQ(control.release(), std::nullopt) << "the background";
    EXPECT_EQ(control.release(), std::nullopt) << "no press";
}

TEST(CameraControl, APanKeepsTheSurfaceUnderTheCursor)
{
    const Scene scene = as4Scene();
    CameraControl control(scene, kWindow);
    const auto [x, y] = overSphere3(scene.camera);
    const Camera& c = scene.camera;
    const Vec3 through = c.lower_left + (x / kWindow.width) * (c.lower_right - c.lower_left) +
                         (1 - y / kWindow.height) * (c.upper_left - c.lower_left);
    const auto hit = referenceIntersect(scene, c.eye, through - c.eye);
    ASSERT_TRUE(hit);
    const Vec3 surface = c.eye + hit->t * (through - c.eye);
    control.press(CameraDrag::Pan, x, y, kWindow);
    control.moveTo(x - 70, y + 25, kWindow);
    const auto [sx, sy] = windowPointOf(control.camera(), surface);
    EXPECT_NEAR(sx, x - 70, 1e-6);
    EXPECT_NEAR(sy, y + 25, 1e-6);
}

TEST(CameraControl, TheWheelAndTheKeysMoveByTheirShares)
{
    const Scene scene = as4Scene();
    CameraControl control(scene, kWindow);
    // The view's axis meets no sphere: the target is the point on it at the depth of the
    // spheres' bounding box's centre, z = (-27.5 - 9) / 2.
    constexpr double kDepth = 18.25;
    control.dolly(1);
    expectNear(control.camera().eye, {0, 0, -kDepth * kDollySharePerStep}, 1e-12);
    control.goHome();
    control.travel({1, 0, 0});
    const double step = kDepth * kTravelSharePerStep;
    expectNear(control.camera().eye, {step, 0, 0}, 1e-12);
    control.travel({0, -1, 0}); // still no sphere on the axis
    expectNear(control.camera().eye, {step, -step, 0}, 1e-12);
}

TEST(CameraControl, HomeIsTheStartingCameraToTheBit)
{
    const Scene scene = as4Scene();
    CameraControl control(scene, kWindow);
    control.press(CameraDrag::Orbit, 100, 100, kWindow);
    control.moveTo(300, 50, kWindow);
    control.release();
    control.dolly(3);
    control.travel({0.3, 0, 1});
    EXPECT_FALSE(sameBits(control.camera(), scene.camera));
    control.goHome();
    EXPECT_TRUE(sameBits(control.camera(), scene.camera));
}

TEST(CameraControl, DolliesThroughASphereStayFiniteAndKeepTheShape)
{
    Scene scene = as4Scene();
    scene.spheres[2].center = {0, 0, -10}; // on the view's axis: the target is on its surface
    CameraControl control(scene, kWindow);
    const double width = length(scene.camera.lower_right - scene.camera.lower_left);
    for (int i = 0; i < 200; ++i) {
        control.dolly(1);
        const Camera& c = control.camera();
        ASSERT_TRUE(std::isfinite(c.eye.z)) << "step " << i;
        ASSERT_NEAR(length(c.lower_right - c.lower_left), width, 1e-9);
        ASSERT_NEAR(length(c.eye - viewportCentre(c)), 3, 1e-9);
    }
    EXPECT_LT(control.camera().eye.z, -11) << "through the sphere and beyond";
}

TEST(CameraControl, ADollyAwayStopsWithinReach)
{
    const Scene scene = as4Scene();
    CameraControl control(scene, kWindow);
    int moved = 0;
    for (int i = 0; i < 2000; ++i)
        moved += control.dolly(-5) ? 1 : 0;
    const Camera& c = control.camera();
    EXPECT_GT(moved, 10);
    EXPECT_LT(moved, 2000) << "the steps grow with the distance: it must stop somewhere";
    EXPECT_TRUE(std::isfinite(c.eye.z) && std::isfinite(c.upper_right.z));
    EXPECT_LT(length(c.eye), 2 * kFarthestExtents * 30) << "the AS4 spheres span about 30";
    EXPECT_FALSE(control.dolly(-5)) << "farther still is refused";
    EXPECT_TRUE(control.travel({0, 0, 1})) << "back is fine";
}

} // namespace
} // namespace rc
