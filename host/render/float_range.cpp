#include "host/render/float_range.h"

#include "host/field_path.h"
#include "host/message_text.h"

#include <cmath>

namespace rc {

namespace {

// Full precision, exponents written as in the scene files ("1e18", not "1e+18").
std::string number(double value)
{
    std::string text = fullPrecision(value);
    if (const auto plus = text.find("e+"); plus != std::string::npos)
        text.erase(plus + 1, 1);
    return text;
}

class RangeCheck {
public:
    void length(const FieldPath& field, double value)
    {
        if (std::abs(value) > kMaxFloatLength)
            fail(field, value, "its square overflows float",
                 "[-" + number(kMaxFloatLength) + ", " + number(kMaxFloatLength) + "]");
    }

    void length(const FieldPath& field, Vec3 v)
    {
        length(field + "[0]", v.x);
        length(field + "[1]", v.y);
        length(field + "[2]", v.z);
    }

    void radius(const FieldPath& field, double value)
    {
        if (value < kMinFloatRadius || value > kMaxFloatLength)
            fail(field, value, "its square leaves float's range",
                 "[" + number(kMinFloatRadius) + ", " + number(kMaxFloatLength) + "]");
    }

    void factor(const FieldPath& field, double value)
    {
        if (value > kMaxFloatFactor)
            fail(field, value, "a product of three such factors overflows float",
                 "up to " + number(kMaxFloatFactor));
    }

    void colour(const FieldPath& field, Rgb c)
    {
        factor(field + "[0]", c.x);
        factor(field + "[1]", c.y);
        factor(field + "[2]", c.z);
    }

    void exponent(const FieldPath& field, double value)
    {
        if ((value > 0 && value < kMinFloatExponent) || value > kMaxFloatExponent)
            fail(field, value, "float rounds it to 0 or infinity",
                 "0 or [" + number(kMinFloatExponent) + ", " + number(kMaxFloatExponent) + "]");
    }

    const std::optional<FloatRangeProblem>& problem() const { return problem_; }

private:
    void fail(const FieldPath& field, double value, const std::string& reason,
              const std::string& allowed)
    {
        if (!problem_)
            problem_ = FloatRangeProblem{field.text(), value, reason, allowed};
    }

    std::optional<FloatRangeProblem> problem_;
};

void checkSphere(RangeCheck& check, const FieldPath& path, const Sphere& s)
{
    check.length(path + ".center", s.center);
    check.radius(path + ".radius", s.radius);
    check.colour(path + ".color", s.color);
    check.factor(path + ".material.ka", s.material.ka);
    check.factor(path + ".material.kd", s.material.kd);
    check.factor(path + ".material.ks", s.material.ks);
    check.exponent(path + ".material.ksp", s.material.ksp);
}

} // namespace

std::optional<FloatRangeProblem> floatRangeProblem(const Scene& scene)
{
    RangeCheck check;
    const Camera& c = scene.camera;
    check.length("camera.eye", c.eye);
    check.length("camera.viewport.ll", c.lower_left);
    check.length("camera.viewport.ul", c.upper_left);
    check.length("camera.viewport.lr", c.lower_right);
    check.length("camera.viewport.ur", c.upper_right);
    check.colour("background", scene.background);
    const FieldPath spheres = "spheres", lights = "lights";
    for (std::size_t i = 0; i < scene.spheres.size(); ++i)
        checkSphere(check, spheres[i], scene.spheres[i]);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const FieldPath path = lights[i];
        if (const auto* p = std::get_if<PointLight>(&scene.lights[i]))
            check.length(path + ".position", p->position);
        std::visit([&](const auto& l) { check.colour(path + ".color", l.color); }, scene.lights[i]);
    }
    return check.problem();
}

std::string describe(const FloatRangeProblem& problem)
{
    return problem.field + " = " + number(problem.value) + " is beyond float: " + problem.reason +
           " (allowed in float: " + problem.allowed + ")";
}

} // namespace rc
