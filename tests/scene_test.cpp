// The scene model: the AS4 default as docs/spec.md tabulates it, and validation messages
// that name the field, the value and what is allowed.
#include "host/errors.h"
#include "host/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace rc {
namespace {

TEST(As4Scene, MatchesSpecNotesTable)
{
    const Scene s = as4Scene();
    ASSERT_EQ(s.spheres.size(), 3u);
    EXPECT_EQ(s.spheres[0].center.x, -2.5);
    EXPECT_EQ(s.spheres[0].radius, 2.0);
    EXPECT_EQ(s.spheres[0].material.ksp, 150.0);
    EXPECT_EQ(s.spheres[0].material.ksm, 1.0);
    EXPECT_EQ(s.spheres[1].center.z, -25.0);
    EXPECT_EQ(s.spheres[1].material.ka, 0.4);
    EXPECT_EQ(s.spheres[2].color.y, 0.9);
    EXPECT_EQ(s.spheres[2].material.ksm, 0.5);
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(std::get<AmbientLight>(s.lights[0]).color.x, 0.5);
    EXPECT_EQ(std::get<DirectionalLight>(s.lights[1]).direction.z, -0.5);
    EXPECT_EQ(std::get<PointLight>(s.lights[2]).color.x, 1.39);
    EXPECT_EQ(s.camera.upper_right.z, -3.0);
    EXPECT_NO_THROW(validateScene(s, "as4"));
}

std::string validationMessage(const std::function<void(Scene&)>& edit)
{
    Scene s = as4Scene();
    edit(s);
    try {
        validateScene(s, "scene.json");
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(SceneValidation, NamesOriginFieldValueAndRange)
{
    EXPECT_EQ(validationMessage([](Scene& s) { s.spheres[1].radius = 0; }),
              "scene.json: spheres[1].radius is 0; allowed: > 0");
    EXPECT_EQ(validationMessage([](Scene& s) { s.spheres[0].material.ksm = 1.5; }),
              "scene.json: spheres[0].material.ksm is 1.5; allowed: in [0, 1]");
    EXPECT_EQ(validationMessage([](Scene& s) { s.spheres[2].color.z = -1; }),
              "scene.json: spheres[2].color[2] is -1; allowed: >= 0");
    EXPECT_EQ(validationMessage([](Scene& s) {
                  s.spheres[0].center.y = std::numeric_limits<double>::quiet_NaN();
              }),
              "scene.json: spheres[0].center[1] is nan; allowed: a finite number");
    EXPECT_EQ(validationMessage([](Scene& s) { s.spheres[0].material.ksp = HUGE_VAL; }),
              "scene.json: spheres[0].material.ksp is inf; allowed: a finite number");
}

TEST(SceneValidation, RefusesDegenerateGeometry)
{
    EXPECT_NE(validationMessage([](Scene& s) { s.spheres.clear(); }).find("at least one sphere"),
              std::string::npos);
    EXPECT_NE(validationMessage([](Scene& s) {
                  std::get<DirectionalLight>(s.lights[1]).direction = {0, 0, 0};
              }).find("lights[1].direction is [0, 0, 0]"),
              std::string::npos);
    EXPECT_NE(validationMessage([](Scene& s) {
                  s.camera.upper_left = s.camera.lower_left;
              }).find("degenerate"),
              std::string::npos);
    EXPECT_NE(validationMessage([](Scene& s) {
                  s.camera.upper_right.z = -4;
              }).find("not a parallelogram"),
              std::string::npos);
}

// Viewports with edges of 1e-100 to about 1.5e-81 lie within the range and are accepted, not
// refused as degenerate because their area underflows. Every scale in the range is taken.
TEST(SceneValidation, TinyAndHugeViewportsWithinTheRangeAreAccepted)
{
    for (double scale : {1.5e-81, 1e-90, 1e-99, 1e90, 1e99}) {
        EXPECT_EQ(
            validationMessage([&](Scene& s) {
                Camera& c = s.camera;
                for (Vec3* corner : {&c.lower_left, &c.upper_left, &c.lower_right, &c.upper_right})
                    *corner = c.eye + scale * (*corner - c.eye);
            }),
            "(accepted)")
            << scale;
    }
}

// An eye on the viewport's plane would render a blank image silently: refused, as a flat
// viewport is.
TEST(SceneValidation, EyeOnTheViewportsPlaneIsRefused)
{
    EXPECT_EQ(validationMessage([](Scene& s) {
                  Camera& c = s.camera;
                  c.eye = c.lower_left + 0.5 * (c.upper_left - c.lower_left) +
                          3.0 * (c.lower_right - c.lower_left);
              }),
              "scene.json: camera.eye lies on the viewport's plane, so every ray runs along it; "
              "allowed: an eye off that plane");
}

// Values are printed at full precision: [1e-320, 0, 0] as written, not as "is [0, 0, 0]", and
// numbers at neither 17 digits ("0.10000000000000001") nor too few.
TEST(SceneValidation, PrintsValuesAtFullPrecision)
{
    EXPECT_EQ(validationMessage([](Scene& s) {
                  std::get<DirectionalLight>(s.lights[1]).direction = {1e-320, 0, 0};
              }),
              "scene.json: lights[1].direction is [1e-320, 0, 0], whose length is out of range; "
              "allowed: a vector of length in [1e-150, 1e+150]");
    EXPECT_EQ(validationMessage([](Scene& s) {
                  std::get<DirectionalLight>(s.lights[1]).direction = {0, 1e200, -0.1};
              }),
              "scene.json: lights[1].direction is [0, 1e+200, -0.1], whose length is out of "
              "range; allowed: a vector of length in [1e-150, 1e+150]");
    EXPECT_EQ(validationMessage([](Scene& s) { s.spheres[0].material.ksm = 1.1; }),
              "scene.json: spheres[0].material.ksm is 1.1; allowed: in [0, 1]");
    EXPECT_EQ(validationMessage([](Scene& s) { s.spheres[0].radius = -4.9406564584124654e-324; }),
              "scene.json: spheres[0].radius is -5e-324; allowed: > 0");
}

// A viewport scaled by 1e200 or 1e-200 is said to be out of range, not "degenerate (its corners lie
// on one line)" because its area overflows or underflows.
TEST(SceneValidation, ViewportOutOfRangeIsSaidSo)
{
    for (double scale : {1e200, 1e-200}) {
        const std::string message = validationMessage([&](Scene& s) {
            Camera& c = s.camera;
            for (Vec3* corner : {&c.lower_left, &c.upper_left, &c.lower_right, &c.upper_right})
                *corner = scale * *corner;
        });
        EXPECT_EQ(message.find("degenerate"), std::string::npos) << message;
        EXPECT_NE(message.find("camera.viewport is out of range (ll to lr spans "),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("allowed: edges of length in [1e-100, 1e+100]"), std::string::npos)
            << message;
    }
    EXPECT_EQ(
        validationMessage([](Scene& s) {
            Camera& c = s.camera;
            for (Vec3* corner : {&c.lower_left, &c.upper_left, &c.lower_right, &c.upper_right})
                *corner = 1e50 * *corner;
        }),
        "(accepted)");
}

} // namespace
} // namespace rc
