#include "host/render/conditioning.h"

#include "host/errors.h"
#include "host/opencl/device.h"
#include "host/render/float_range.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace rc {

namespace {

// The model. A float kernel forms f = e - c and b = -f.d from float inputs, so the
// centre-to-ray vector it works with is off by about kRoundings float epsilons of the
// largest coordinate involved (|e|, |c|, |e - c|). That error, relative to
//  - the radius, tilts the normal; a highlight of exponent ksp sharpens it by ~sqrt(ksp);
//  - the footprint of a pixel at the silhouette's distance, moves the silhouette.
//  - |e - c|^2 - r^2, the eye's clearance, which decides inside/outside and the near root,
//    is formed from |e - c|^2 with error ~2 epsilon |e - c|^2.
// The limits were calibrated on tests/scenes: the cases that float renders within
// tolerance stay below them with margin, the ones it fails (far_sphere_1e4/1e5) do not.
constexpr double kFloatEpsilon = std::numeric_limits<float>::epsilon();
constexpr double kRoundings = 4;
constexpr double kNormalErrorLimit = 2e-3;
constexpr double kSilhouetteErrorLimit = 0.1; // pixels
constexpr double kClearanceErrorLimit = 0.05;

double angularPixelSize(const Camera& c, int width, int height)
{
    const Vec3 centre = 0.25 * (c.lower_left + c.lower_right + c.upper_left + c.upper_right);
    const double distance = length(centre - c.eye);
    const double across = length(c.lower_right - c.lower_left) / width;
    const double up = length(c.upper_left - c.lower_left) / height;
    return std::min(across, up) / distance;
}

// An error estimate for the note: two digits, and past kLargestShownEstimate (or where the
// model itself overflowed to inf or nan) only "over 1000", not "-nan" or "4.1e+13".
std::string estimateText(double estimate)
{
    constexpr double kLargestShownEstimate = 1000;
    if (!(estimate <= kLargestShownEstimate))
        return "over 1000";
    std::ostringstream out;
    out.precision(2);
    out << estimate;
    return out.str();
}

} // namespace

FloatConditioning assessFloatConditioning(const Scene& scene, int width, int height,
                                          FirstSphereExponent first)
{
    FloatConditioning worst;
    const Vec3 e = scene.camera.eye;
    const double pixel_angle = angularPixelSize(scene.camera, width, height);
    double worst_ratio = 0;
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const Sphere& s = scene.spheres[k];
        const double distance = length(e - s.center);
        const double scale = std::max({length(e), length(s.center), distance});
        const double position_error = kFloatEpsilon * kRoundings * scale;
        const bool draggable = k == 0 && first == FirstSphereExponent::Draggable;
        const double ksp = draggable ? std::max(s.material.ksp, kDraggableKsp) : s.material.ksp;
        const double normal_error = position_error / s.radius * (1 + std::sqrt(ksp));
        const double silhouette_distance =
            distance > s.radius ? std::sqrt(distance * distance - s.radius * s.radius) : distance;
        const double footprint = pixel_angle * std::max(silhouette_distance, s.radius);
        const double silhouette_error = position_error / footprint;
        const double clearance = std::abs(distance * distance - s.radius * s.radius);
        const double clearance_error =
            clearance > 0 ? kFloatEpsilon * kRoundings * distance * distance / clearance : HUGE_VAL;
        const double ratio =
            std::max({normal_error / kNormalErrorLimit, silhouette_error / kSilhouetteErrorLimit,
                      clearance_error / kClearanceErrorLimit});
        if (ratio > worst_ratio) {
            worst_ratio = ratio;
            worst = {normal_error, silhouette_error, clearance_error, k, ratio > 1};
        }
    }
    return worst;
}

ArithmeticChoice chooseArithmetic(Precision requested, const Scene& scene, int width, int height,
                                  FirstSphereExponent first, const cl::Device& device)
{
    const bool has_double = deviceSupportsDouble(device);
    switch (requested) {
    case Precision::Fast:
        if (const auto problem = floatRangeProblem(scene))
            throw UsageError("--precision fast renders in float, and " + describe(*problem) +
                             "; use --precision precise or double");
        return {KernelArithmetic::FastFloat, {}};
    case Precision::Double:
        if (!has_double)
            throw RuntimeFailure("--precision double needs fp64, which " +
                                 device.getInfo<CL_DEVICE_NAME>() + " does not have");
        return {KernelArithmetic::Double, {}};
    case Precision::Precise:
        break;
    }
    if (const auto problem = floatRangeProblem(scene)) {
        if (!has_double)
            throw RuntimeFailure(describe(*problem) + ", and " + device.getInfo<CL_DEVICE_NAME>() +
                                 " has no fp64 (float-float is not built yet)");
        return {KernelArithmetic::Double, "note: " + describe(*problem) + "; rendering in fp64"};
    }
    const FloatConditioning c = assessFloatConditioning(scene, width, height, first);
    if (!c.beyond_float)
        return {KernelArithmetic::Float, {}};
    std::ostringstream why;
    why.precision(2);
    why << "spheres[" << c.worst_sphere << "] is beyond float at " << width << "x" << height
        << " (estimated normal error " << estimateText(c.normal_error) << ", silhouette error "
        << estimateText(c.silhouette_error) << " px, clearance error "
        << estimateText(c.clearance_error) << ")";
    if (has_double)
        return {KernelArithmetic::Double, "note: " + why.str() + "; rendering in fp64"};
    return {KernelArithmetic::Float,
            "warning: " + why.str() + ", and this device has no fp64: expect visible error"};
}

} // namespace rc
