#include "host/render/conditioning.h"

#include "host/errors.h"
#include "host/opencl/device.h"
#include "host/render/float_range.h"
#include "host/scene/camera_motion.h"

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
// The extended path's inputs are hi + lo pairs of floats (48 bits); float-float's
// operations keep about 46 of them. The fp64 path starts from the same pairs.
constexpr double kExtendedUnitRoundoff = 0x1p-46;
// Spheres beyond float that together cover at most this share of the pixel centres are
// left in float (the clutter scene's tiny far spheres: 422 of its 1,001 are beyond float
// by the model, and together cover well under one pixel).
constexpr double kNegligibleShare = 5e-5;
constexpr double kPi = 3.14159265358979323846;

double angularPixelSize(const Camera& c, int width, int height)
{
    const double distance = length(viewportCentre(c) - c.eye);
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

// One sphere's errors under a kernel whose rounding is `unit_roundoff`, and the worst of
// their ratios to the limits (above 1: beyond that arithmetic).
struct SphereErrors {
    double normal = 0, silhouette = 0, clearance = 0, ratio = 0;
};

SphereErrors sphereErrors(const Scene& scene, std::size_t k, double pixel_angle,
                          EditedSphereExponent exponent, double unit_roundoff)
{
    const Vec3 e = scene.camera.eye;
    const Sphere& s = scene.spheres[k];
    const double distance = length(e - s.center);
    const double scale = std::max({length(e), length(s.center), distance});
    const double position_error = unit_roundoff * kRoundings * scale;
    const bool draggable = k == scene.edited_sphere && exponent == EditedSphereExponent::Draggable;
    const double ksp = draggable ? std::max(s.material.ksp, kDraggableKsp) : s.material.ksp;
    SphereErrors out;
    out.normal = position_error / s.radius * (1 + std::sqrt(ksp));
    const double silhouette_distance =
        distance > s.radius ? std::sqrt(distance * distance - s.radius * s.radius) : distance;
    const double footprint = pixel_angle * std::max(silhouette_distance, s.radius);
    out.silhouette = position_error / footprint;
    const double clearance = std::abs(distance * distance - s.radius * s.radius);
    out.clearance =
        clearance > 0 ? unit_roundoff * kRoundings * distance * distance / clearance : HUGE_VAL;
    out.ratio = std::max({out.normal / kNormalErrorLimit, out.silhouette / kSilhouetteErrorLimit,
                          out.clearance / kClearanceErrorLimit});
    return out;
}

FloatConditioning assessConditioning(const Scene& scene, int width, int height,
                                     EditedSphereExponent exponent, double unit_roundoff)
{
    FloatConditioning worst;
    const double pixel_angle = angularPixelSize(scene.camera, width, height);
    double worst_ratio = 0;
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const SphereErrors e = sphereErrors(scene, k, pixel_angle, exponent, unit_roundoff);
        if (e.ratio > worst_ratio) {
            worst_ratio = e.ratio;
            worst = {e.normal, e.silhouette, e.clearance, k, e.ratio > 1};
        }
    }
    return worst;
}

} // namespace

FloatConditioning assessFloatConditioning(const Scene& scene, int width, int height,
                                          EditedSphereExponent exponent)
{
    return assessConditioning(scene, width, height, exponent, kFloatEpsilon);
}

FloatConditioning assessExtendedConditioning(const Scene& scene, int width, int height,
                                             EditedSphereExponent exponent)
{
    return assessConditioning(scene, width, height, exponent, kExtendedUnitRoundoff);
}

namespace {

// About how many pixel centres sphere k covers: its disc's area in pixels (unbounded where
// the eye is inside or on it).
double coveredPixels(const Scene& scene, std::size_t k, double pixel_angle)
{
    const Sphere& s = scene.spheres[k];
    const double distance = length(scene.camera.eye - s.center);
    if (!(distance > s.radius))
        return HUGE_VAL;
    const double angular_radius = std::asin(s.radius / distance) / pixel_angle;
    return kPi * angular_radius * angular_radius;
}

} // namespace

std::vector<bool> spheresBeyondFloat(const Scene& scene, int width, int height,
                                     EditedSphereExponent exponent)
{
    const double pixel_angle = angularPixelSize(scene.camera, width, height);
    std::vector<bool> beyond(scene.spheres.size());
    std::vector<std::pair<double, std::size_t>> by_coverage;
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        beyond[k] = sphereErrors(scene, k, pixel_angle, exponent, kFloatEpsilon).ratio > 1;
        if (beyond[k])
            by_coverage.emplace_back(coveredPixels(scene, k, pixel_angle), k);
    }
    // The smallest on screen stay in float while together they cover no more than
    // kNegligibleShare of the pixels: whatever float does to them is that many pixels at
    // most, a tenth of what the hard cases allow.
    std::sort(by_coverage.begin(), by_coverage.end());
    const double negligible = kNegligibleShare * double(width) * double(height);
    double covered = 0;
    for (const auto& [pixels, k] : by_coverage) {
        covered += pixels;
        if (covered > negligible)
            break;
        beyond[k] = false;
    }
    return beyond;
}

ExtendedPath preferredExtendedPath(const cl::Device& device)
{
    const bool cpu = (device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0;
    return cpu && deviceSupportsDouble(device) ? ExtendedPath::Fp64 : ExtendedPath::FloatFloat;
}

namespace {

std::string conditioningText(const FloatConditioning& c)
{
    return "estimated normal error " + estimateText(c.normal_error) + ", silhouette error " +
           estimateText(c.silhouette_error) + " px, clearance error " +
           estimateText(c.clearance_error);
}

std::size_t countOf(const std::vector<bool>& marks)
{
    return std::size_t(std::count(marks.begin(), marks.end(), true));
}

// The precise mode for a scene within float's range.
ArithmeticChoice choosePrecise(const Scene& scene, int width, int height,
                               EditedSphereExponent exponent, const cl::Device& device)
{
    // none beyond float, or only spheres too small on screen to matter
    const std::size_t beyond = countOf(spheresBeyondFloat(scene, width, height, exponent));
    if (beyond == 0)
        return {};
    const FloatConditioning c = assessFloatConditioning(scene, width, height, exponent);
    const bool has_double = deviceSupportsDouble(device);
    std::ostringstream size;
    size << width << "x" << height;
    if (castsShadows(scene) || reflects(scene)) {
        // The traced kernels have no extended path: fp64 throughout, where there is fp64.
        const std::string why = std::to_string(beyond) + " of " +
                                std::to_string(scene.spheres.size()) +
                                " sphere(s) beyond float at " + size.str() +
                                ", and shadows and reflections have no extended path";
        if (has_double)
            return {KernelArithmetic::Double, ExtendedPath::None, ExtendedSpheres::BeyondFloat,
                    "note: " + why + "; rendering in fp64"};
        return {KernelArithmetic::Float, ExtendedPath::None, ExtendedSpheres::BeyondFloat,
                "warning: " + why + ", and this device has no fp64: expect visible error"};
    }
    const FloatConditioning x = assessExtendedConditioning(scene, width, height, exponent);
    if (x.beyond_float) {
        const std::string why = "spheres[" + std::to_string(x.worst_sphere) +
                                "] is beyond float-float at " + size.str() + " (" +
                                conditioningText(x) + ")";
        if (has_double)
            return {KernelArithmetic::Double, ExtendedPath::None, ExtendedSpheres::BeyondFloat,
                    "note: " + why + "; rendering in fp64"};
        return {KernelArithmetic::Float, ExtendedPath::FloatFloat, ExtendedSpheres::BeyondFloat,
                "warning: " + why + ", and this device has no fp64: expect visible error"};
    }
    const ExtendedPath path = preferredExtendedPath(device);
    return {KernelArithmetic::Float, path, ExtendedSpheres::BeyondFloat,
            "note: " + std::to_string(beyond) + " of " + std::to_string(scene.spheres.size()) +
                " sphere(s) beyond float at " + size.str() + " (worst spheres[" +
                std::to_string(c.worst_sphere) + "]: " + conditioningText(c) + "); they take the " +
                extendedPathName(path) + " path"};
}

} // namespace

ArithmeticChoice chooseArithmetic(Precision requested, const Scene& scene, int width, int height,
                                  EditedSphereExponent exponent, const cl::Device& device)
{
    const bool has_double = deviceSupportsDouble(device);
    switch (requested) {
    case Precision::Fast:
        if (const auto problem = floatRangeProblem(scene))
            throw UsageError("--precision fast renders in float, and " + describe(*problem) +
                             "; use --precision precise or double");
        return {KernelArithmetic::FastFloat, ExtendedPath::None, ExtendedSpheres::BeyondFloat, {}};
    case Precision::FloatFloat:
        if (const auto problem = floatRangeProblem(scene))
            throw UsageError("--precision float-float has float's range, and " +
                             describe(*problem) + "; use --precision precise or double");
        return {KernelArithmetic::Float, ExtendedPath::FloatFloat, ExtendedSpheres::Every, {}};
    case Precision::Double:
        if (!has_double)
            throw RuntimeFailure("--precision double needs fp64, which " +
                                 device.getInfo<CL_DEVICE_NAME>() + " does not have");
        return {KernelArithmetic::Double, ExtendedPath::None, ExtendedSpheres::BeyondFloat, {}};
    case Precision::Precise:
        break;
    }
    if (const auto problem = floatRangeProblem(scene)) {
        if (!has_double)
            throw RuntimeFailure(describe(*problem) + ", and " + device.getInfo<CL_DEVICE_NAME>() +
                                 " has no fp64 (float-float has float's range)");
        return {KernelArithmetic::Double, ExtendedPath::None, ExtendedSpheres::BeyondFloat,
                "note: " + describe(*problem) + "; rendering in fp64"};
    }
    return choosePrecise(scene, width, height, exponent, device);
}

namespace {

// fast float < float < float with an extended path < fp64
int precisionRank(KernelArithmetic arithmetic, ExtendedPath path)
{
    switch (arithmetic) {
    case KernelArithmetic::FastFloat:
        return 0;
    case KernelArithmetic::Float:
        return path == ExtendedPath::None ? 1 : 2;
    case KernelArithmetic::Double:
        return 3;
    }
    return 0;
}

} // namespace

bool coversChoice(KernelArithmetic arithmetic, ExtendedPath path, const ArithmeticChoice& need)
{
    return precisionRank(arithmetic, path) >= precisionRank(need.arithmetic, need.extended);
}

} // namespace rc
