#include "host/scene/scene.h"

#include "host/errors.h"
#include "host/field_path.h"
#include "host/message_text.h"

#include <algorithm>
#include <cmath>

namespace rc {

Scene as4Scene()
{
    Scene s;
    s.camera.eye = {0.0, 0.0, 0.0};
    s.camera.lower_left = {-1.0, -1.0, -3.0};
    s.camera.upper_left = {-1.0, 1.0, -3.0};
    s.camera.lower_right = {1.0, -1.0, -3.0};
    s.camera.upper_right = {1.0, 1.0, -3.0};
    s.background = {0.0, 0.0, 0.0};

    // sphere 1 (metal), sphere 2 (shiny plastic), sphere 3 (chalky)
    s.spheres.push_back({{-2.5, -1.5, -17.0}, 2.0, {0.4, 0.5, 0.9}, {0.1, 0.5, 0.5, 150.0, 1.0}});
    s.spheres.push_back({{0.0, 4.0, -25.0}, 2.5, {0.9, 0.4, 0.5}, {0.4, 0.2, 0.5, 20.0, 0.0}});
    s.spheres.push_back({{1.5, -1.5, -10.0}, 1.0, {0.5, 0.9, 0.4}, {0.5, 0.5, 0.3, 4.0, 0.5}});

    s.lights.push_back(AmbientLight{{0.5, 0.2, 0.2}});
    s.lights.push_back(DirectionalLight{{0.5, 0.5, -0.5}, {0.4, 0.8, 1.2}});
    s.lights.push_back(PointLight{{0.0, 0.0, -14.0}, {1.39, 0.2, 0.2}});
    return s;
}

bool castsShadows(const Scene& scene)
{
    return std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& light) {
        return std::visit(
            [](const auto& l) {
                if constexpr (requires { l.shadows; })
                    return l.shadows;
                return false;
            },
            light);
    });
}

bool reflects(const Scene& scene)
{
    const auto mirror = [](const Sphere& s) { return isMirror(s.material); };
    return scene.max_depth > 0 && std::any_of(scene.spheres.begin(), scene.spheres.end(), mirror);
}

namespace {

constexpr double kMinVectorLength = 1e-150; // its square is still a normal double
constexpr double kMaxVectorLength = 1e150;
constexpr double kMinViewportEdge = 1e-100; // the area test multiplies two edges by 1e-9
constexpr double kMaxViewportEdge = 1e100;

class SceneChecker {
public:
    SceneChecker(const std::string& origin, const UnderflowedLiterals* underflowed)
        : origin_(origin), underflowed_(underflowed)
    {
    }

    void finite(const FieldPath& path, double value) const
    {
        if (!std::isfinite(value))
            fail(path, value, "a finite number");
    }

    void finite(const FieldPath& path, Vec3 v) const
    {
        finite(path + "[0]", v.x);
        finite(path + "[1]", v.y);
        finite(path + "[2]", v.z);
    }

    void atLeast(const FieldPath& path, double value, double low) const
    {
        finite(path, value);
        if (value < low)
            fail(path, value, ">= " + number(low));
    }

    void positive(const FieldPath& path, double value) const
    {
        finite(path, value);
        if (!(value > 0))
            fail(path, value, "> 0");
    }

    void within(const FieldPath& path, double value, double low, double high) const
    {
        finite(path, value);
        if (value < low || value > high)
            fail(path, value, "in [" + number(low) + ", " + number(high) + "]");
    }

    void colour(const FieldPath& path, Rgb c) const
    {
        atLeast(path + "[0]", c.x, 0);
        atLeast(path + "[1]", c.y, 0);
        atLeast(path + "[2]", c.z, 0);
    }

    // Non-zero, and of a length that double can normalise (1e-320 squares to 0).
    void normalisable(const FieldPath& path, Vec3 v) const
    {
        finite(path, v);
        if (v.x == 0 && v.y == 0 && v.z == 0)
            fail(path, "is " + writtenVector(path) + "; allowed: a non-zero vector");
        const double len = length(v);
        if (!(len >= kMinVectorLength && len <= kMaxVectorLength))
            fail(path, "is " + vectorText(v) +
                           ", whose length is out of range; allowed: a "
                           "vector of length in [" +
                           number(kMinVectorLength) + ", " + number(kMaxVectorLength) + "]");
    }

    [[noreturn]] void fail(const FieldPath& path, double value, const std::string& allowed) const
    {
        throw UsageError(origin_ + ": " + path.text() + " is " + written(path.text(), value) +
                         "; allowed: " + allowed);
    }

    [[noreturn]] void fail(const FieldPath& path, const std::string& problem) const
    {
        throw UsageError(origin_ + ": " + path.text() + " " + problem);
    }

    static std::string number(double v) { return fullPrecision(v); }

    static std::string vectorText(Vec3 v)
    {
        return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]";
    }

private:
    // How the file wrote the number at `path`, where that underflowed to 0.
    const std::string* underflowedAt(const std::string& path) const
    {
        if (!underflowed_)
            return nullptr;
        const auto found = underflowed_->find(path);
        return found == underflowed_->end() ? nullptr : &found->second;
    }

    // The value as its file wrote it where that underflowed to 0, else as a number.
    std::string written(const std::string& path, double value) const
    {
        if (const std::string* literal = underflowedAt(path))
            return *literal + ", which underflows to 0 in double";
        return number(value);
    }

    // A zero vector, each component as written: "[1e-400, 0, 0], which underflows to
    // [0, 0, 0] in double".
    std::string writtenVector(const FieldPath& path) const
    {
        std::string text = "[";
        bool underflows = false;
        for (int i = 0; i < 3; ++i) {
            const std::string* literal = underflowedAt(path.text() + "[" + std::to_string(i) + "]");
            underflows = underflows || literal;
            text += (i ? ", " : "") + (literal ? *literal : std::string("0"));
        }
        return text + "]" + (underflows ? ", which underflows to [0, 0, 0] in double" : "");
    }

    std::string origin_;
    const UnderflowedLiterals* underflowed_;
};

// The largest magnitude among v's components: a length that cannot overflow.
double extent(Vec3 v)
{
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// Edges so long or short that their squares leave double's range would look degenerate
// (1e-200 squares to 0, 1e200 to infinity): say what is really wrong.
void checkViewportRange(const SceneChecker& check, Vec3 across, Vec3 up)
{
    const auto outOfRange = [](double e) {
        return e != 0 && (e < kMinViewportEdge || e > kMaxViewportEdge);
    };
    if (outOfRange(extent(across)) || outOfRange(extent(up)))
        check.fail("camera.viewport",
                   "is out of range (ll to lr spans " + SceneChecker::number(extent(across)) +
                       ", ll to ul spans " + SceneChecker::number(extent(up)) +
                       "); allowed: edges of length in [" + SceneChecker::number(kMinViewportEdge) +
                       ", " + SceneChecker::number(kMaxViewportEdge) + "]");
}

void checkCamera(const SceneChecker& check, const Camera& c)
{
    check.finite("camera.eye", c.eye);
    check.finite("camera.viewport.ll", c.lower_left);
    check.finite("camera.viewport.ul", c.upper_left);
    check.finite("camera.viewport.lr", c.lower_right);
    check.finite("camera.viewport.ur", c.upper_right);

    // The sampler is bilinear over any quadrilateral, but a viewport that is not a
    // parallelogram is almost always a typo, and a flat one samples nothing.
    checkViewportRange(check, c.lower_right - c.lower_left, c.upper_left - c.lower_left);
    // Measured in units of the longest edge's largest component, so that the products
    // below neither underflow (edges of 1e-100 have areas of 1e-200, whose own products
    // vanish) nor overflow.
    const double unit =
        std::max(extent(c.lower_right - c.lower_left), extent(c.upper_left - c.lower_left));
    const double inverse = unit > 0 ? 1 / unit : 0;
    const Vec3 across = inverse * (c.lower_right - c.lower_left);
    const Vec3 up = inverse * (c.upper_left - c.lower_left);
    const Vec3 skew = inverse * (c.upper_right - c.upper_left - (c.lower_right - c.lower_left));
    const double scale = std::max(length(across), length(up)); // in [1, sqrt(3)], or 0
    constexpr double kRelativeTolerance = 1e-9;
    const Vec3 normal = cross(across, up);
    if (unit == 0 || length(normal) <= kRelativeTolerance * scale * scale)
        check.fail("camera.viewport", "is degenerate (its corners lie on one line); allowed: a "
                                      "parallelogram with non-zero area");
    if (length(skew) > kRelativeTolerance * scale)
        check.fail("camera.viewport", "is not a parallelogram (ur - ul != lr - ll); allowed: "
                                      "corners with ur = ul + lr - ll");
    // An eye on the viewport's plane sees it edge-on: every ray would run along it.
    const Vec3 to_eye = inverse * (c.eye - c.lower_left);
    if (std::abs(dot(to_eye, normalize(normal))) <= kRelativeTolerance * scale)
        check.fail("camera.eye", "lies on the viewport's plane, so every ray runs along it; "
                                 "allowed: an eye off that plane");
}

void checkSphere(const SceneChecker& check, const FieldPath& path, const Sphere& s)
{
    check.finite(path + ".center", s.center);
    check.positive(path + ".radius", s.radius);
    check.colour(path + ".color", s.color);
    check.atLeast(path + ".material.ka", s.material.ka, 0);
    check.atLeast(path + ".material.kd", s.material.kd, 0);
    check.atLeast(path + ".material.ks", s.material.ks, 0);
    check.atLeast(path + ".material.ksp", s.material.ksp, 0);
    check.within(path + ".material.ksm", s.material.ksm, 0, 1);
    check.colour(path + ".material.kr", s.material.kr);
}

void checkLight(const SceneChecker& check, const FieldPath& path, const Light& light)
{
    if (const auto* d = std::get_if<DirectionalLight>(&light))
        check.normalisable(path + ".direction", d->direction);
    if (const auto* p = std::get_if<PointLight>(&light))
        check.finite(path + ".position", p->position);
    std::visit([&](const auto& l) { check.colour(path + ".color", l.color); }, light);
}

} // namespace

void validateCamera(const Camera& camera, const std::string& origin)
{
    checkCamera(SceneChecker(origin, nullptr), camera);
}

void validateScene(const Scene& scene, const std::string& origin,
                   const UnderflowedLiterals* underflowed)
{
    const SceneChecker check(origin, underflowed);
    checkCamera(check, scene.camera);
    check.colour("background", scene.background);
    if (scene.spheres.empty())
        check.fail("spheres", "is empty; allowed: at least one sphere");
    const FieldPath spheres = "spheres", lights = "lights";
    for (std::size_t i = 0; i < scene.spheres.size(); ++i)
        checkSphere(check, spheres[i], scene.spheres[i]);
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        checkLight(check, lights[i], scene.lights[i]);
}

} // namespace rc
