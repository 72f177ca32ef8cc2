// The scene model: the AS4 default as spec-notes tabulates it, and validation messages
// that name the field, the value and what is allowed.
#include "host/errors.h"
#include "host/scene.h"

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

} // namespace
} // namespace rc
