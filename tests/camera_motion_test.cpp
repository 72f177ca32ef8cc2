// The camera's moves (host/scene/camera_motion.h): orbits, travel and dollies keep the
// viewport's shape and its place relative to the eye; an orbit keeps the eye's distance to
// the pivot and a full turn comes back; the degenerate cases (a pivot at the eye, a dolly
// onto and through its target) stay finite and do what they say.
#include "host/scene/camera_motion.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace rc {
namespace {

constexpr double kShapeTolerance = 1e-9; // relative, after hundreds of moves in double

std::array<Vec3, 5> points(const Camera& c)
{
    return {c.eye, c.lower_left, c.upper_left, c.lower_right, c.upper_right};
}

// Every distance between two of the camera's five points, and the scale they set.
void expectSameShape(const Camera& a, const Camera& b)
{
    const auto pa = points(a), pb = points(b);
    const double scale = length(a.lower_right - a.lower_left);
    for (std::size_t i = 0; i < pa.size(); ++i)
        for (std::size_t j = i + 1; j < pa.size(); ++j)
            EXPECT_NEAR(length(pa[i] - pa[j]), length(pb[i] - pb[j]), kShapeTolerance * scale)
                << "points " << i << " and " << j;
}

void expectNear(Vec3 a, Vec3 b, double tolerance)
{
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraMotion, AxesOfTheAs4Camera)
{
    const CameraAxes a = cameraAxes(as4Scene().camera);
    expectNear(a.right, {1, 0, 0}, 0);
    expectNear(a.up, {0, 1, 0}, 0);
    expectNear(a.forward, {0, 0, -1}, 0);
    expectNear(viewportCentre(as4Scene().camera), {0, 0, -3}, 0);
}

TEST(CameraMotion, OrbitsKeepTheShapeAndTheDistanceToThePivot)
{
    const Camera start = as4Scene().camera;
    const Vec3 pivot{1.5, -1.5, -10};
    const Vec3 vertical = cameraAxes(start).up;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-0.2, 0.2);
    Camera c = start;
    for (int i = 0; i < 500; ++i) {
        c = orbit(c, pivot, vertical, angle(rng), angle(rng));
        ASSERT_NEAR(length(c.eye - pivot), length(start.eye - pivot), 1e-9);
    }
    expectSameShape(start, c);
    // the turntable keeps the right axis level: no roll
    EXPECT_NEAR(dot(cameraAxes(c).right, vertical), 0, 1e-9);
}

TEST(CameraMotion, AFullTurnComesBack)
{
    const Camera start = as4Scene().camera;
    const Vec3 pivot{0, 0, -14};
    Camera c = start;
    constexpr int kSteps = 36;
    for (int i = 0; i < kSteps; ++i)
        c = orbit(c, pivot, {0, 1, 0}, 2 * std::numbers::pi / kSteps, 0);
    for (std::size_t i = 0; i < 5; ++i)
        expectNear(points(c)[i], points(start)[i], 1e-9);
}

TEST(CameraMotion, YawCarriesTheEyeRightAndPitchCarriesItUp)
{
    const Camera start = as4Scene().camera;
    const Vec3 pivot{0, 0, -10};
    const Camera yawed = orbit(start, pivot, {0, 1, 0}, 0.1, 0);
    EXPECT_GT(yawed.eye.x, 0);
    // still looking at the pivot
    EXPECT_NEAR(dot(cameraAxes(yawed).forward, normalize(pivot - yawed.eye)), 1, 1e-12);
    const Camera pitched = orbit(start, pivot, {0, 1, 0}, 0, 0.1);
    EXPECT_GT(pitched.eye.y, 0);
    EXPECT_LT(cameraAxes(pitched).forward.y, 0); // looking down at the pivot
}

TEST(CameraMotion, APivotAtTheEyeTurnsTheViewInPlace)
{
    const Camera start = as4Scene().camera;
    const Camera c = orbit(start, start.eye, {0, 1, 0}, 0.5, 0.3);
    expectNear(c.eye, start.eye, 0);
    expectSameShape(start, c);
    EXPECT_LT(dot(cameraAxes(c).forward, cameraAxes(start).forward), 0.95);
}

TEST(CameraMotion, TravelMovesAlongTheCamerasOwnAxes)
{
    const Camera start = orbit(as4Scene().camera, {0, 0, -10}, {0, 1, 0}, 0.7, 0.2);
    const CameraAxes a = cameraAxes(start);
    const Camera moved = travel(start, {1, 2, 3});
    expectNear(moved.eye - start.eye, a.right + 2 * a.up + 3 * a.forward, 1e-12);
    expectSameShape(start, moved);
    const Camera back = travel(moved, {-1, -2, -3});
    for (std::size_t i = 0; i < 5; ++i)
        expectNear(points(back)[i], points(start)[i], 1e-12);
}

TEST(CameraMotion, ADollyPassesThroughItsTarget)
{
    const Camera start = as4Scene().camera;
    const Vec3 target{0, 0, -10};
    Camera c = dolly(start, target, 0.5, 0.01);
    expectNear(c.eye, {0, 0, -5}, 1e-12);
    expectSameShape(start, c);
    c = dolly(c, target, 1.0, 0.01); // onto the target
    expectNear(c.eye, target, 1e-12);
    c = dolly(c, target, 0.5, 0.01); // at the target: the least step, forwards
    EXPECT_LT(c.eye.z, target.z);
    EXPECT_TRUE(std::isfinite(c.eye.z));
    const Camera away = dolly(start, target, -0.5, 0.01);
    expectNear(away.eye, {0, 0, 5}, 1e-12);
}

TEST(CameraMotion, JsonReadsBackAsTheSameDoubles)
{
    Camera c = orbit(as4Scene().camera, {0.1, 0.2, -9.7}, {0, 1, 0}, 0.123456789, -0.3);
    const std::string json = cameraJson(c);
    EXPECT_NE(json.find("\"viewport\": {\"ll\": ["), std::string::npos) << json;
    // every number is the shortest that reads back: parse the first one, the eye's x
    const std::size_t at = json.find('[') + 1;
    EXPECT_EQ(std::stod(json.substr(at)), c.eye.x) << json;
}

} // namespace
} // namespace rc
