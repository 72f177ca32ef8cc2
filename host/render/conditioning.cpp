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

// How much a highlight sharpens a normal's error on sphere k: 1 + sqrt(ksp), with the
// exponent a drag can give the edited sphere where `exponent` asks for it.
double highlightGain(const Scene& scene, std::size_t k, EditedSphereExponent exponent)
{
    const Sphere& s = scene.spheres[k];
    const bool draggable = k == scene.edited_sphere && exponent == EditedSphereExponent::Draggable;
    const double ksp = draggable ? std::max(s.material.ksp, kDraggableKsp) : s.material.ksp;
    return 1 + std::sqrt(ksp);
}

SphereErrors sphereErrors(const Scene& scene, std::size_t k, double pixel_angle,
                          EditedSphereExponent exponent, double unit_roundoff)
{
    const Vec3 e = scene.camera.eye;
    const Sphere& s = scene.spheres[k];
    const double distance = length(e - s.center);
    const double scale = std::max({length(e), length(s.center), distance});
    const double position_error = unit_roundoff * kRoundings * scale;
    SphereErrors out;
    out.normal = position_error / s.radius * highlightGain(scene, k, exponent);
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

// The diagonal of the box around every sphere and point light: no secondary ray's origin
// (on a sphere) or light lies farther than that from a centre.
double sceneExtent(const Scene& scene)
{
    Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    const auto take = [&](Vec3 low, Vec3 high) {
        lo = {std::min(lo.x, low.x), std::min(lo.y, low.y), std::min(lo.z, low.z)};
        hi = {std::max(hi.x, high.x), std::max(hi.y, high.y), std::max(hi.z, high.z)};
    };
    for (const Sphere& s : scene.spheres) {
        const Vec3 r{s.radius, s.radius, s.radius};
        take(s.center - r, s.center + r);
    }
    for (const PointLight& l : lightsOf<PointLight>(scene))
        take(l.position, l.position);
    return scene.spheres.empty() ? 0 : length(hi - lo);
}

} // namespace

SecondaryConditioning assessSecondaryConditioning(const Scene& scene, EditedSphereExponent exponent)
{
    const double position_error = kFloatEpsilon * kRoundings * sceneExtent(scene);
    const bool mirrors = reflects(scene);
    SecondaryConditioning worst;
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const double gain = mirrors ? highlightGain(scene, k, exponent) : 1;
        const double normal = position_error / scene.spheres[k].radius * gain;
        if (normal > worst.normal_error)
            worst = {normal, k, normal > kNormalErrorLimit};
    }
    return worst;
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

// The precise mode for a traced scene within float's range with `beyond` spheres beyond
// float at width x height: the device's extended path where it covers the eye rays and the
// secondary rays' model holds (assessSecondaryConditioning), else fp64 throughout, or the
// float-float path with a warning where there is no fp64.
ArithmeticChoice chooseTraced(const Scene& scene, int width, int height, std::size_t beyond,
                              EditedSphereExponent exponent, const cl::Device& device)
{
    const std::string count = std::to_string(beyond) + " of " +
                              std::to_string(scene.spheres.size()) + " sphere(s) beyond float at " +
                              std::to_string(width) + "x" + std::to_string(height);
    const FloatConditioning x = assessExtendedConditioning(scene, width, height, exponent);
    const SecondaryConditioning s = assessSecondaryConditioning(scene, exponent);
    if (!x.beyond_float && !s.beyond_float) {
        const ExtendedPath path = preferredExtendedPath(device);
        return {KernelArithmetic::Float, path, ExtendedSpheres::BeyondFloat,
                "note: " + count + "; they take the " + extendedPathName(path) +
                    " path, and shadow and reflected rays start from float-float positions"};
    }
    const std::string why =
        x.beyond_float ? "spheres[" + std::to_string(x.worst_sphere) + "] is beyond float-float (" +
                             conditioningText(x) + ")"
                       : "spheres[" + std::to_string(s.worst_sphere) +
                             "] is beyond float for shadow and reflected rays (estimated normal "
                             "error " +
                             estimateText(s.normal_error) + ")";
    if (deviceSupportsDouble(device))
        return {KernelArithmetic::Double, ExtendedPath::None, ExtendedSpheres::BeyondFloat,
                "note: " + count + ", and " + why + "; rendering in fp64"};
    return {KernelArithmetic::Float, ExtendedPath::FloatFloat, ExtendedSpheres::BeyondFloat,
            "warning: " + count + ", and " + why +
                "; this device has no fp64: expect visible error"};
}

// The precise mode for a scene within float's range.
ArithmeticChoice choosePrecise(const Scene& scene, int width, int height,
                               EditedSphereExponent exponent, const cl::Device& device)
{
    // none beyond float, or only spheres too small on screen to matter
    const std::size_t beyond = countOf(spheresBeyondFloat(scene, width, height, exponent));
    if (beyond == 0)
        return {};
    if (castsShadows(scene) || reflects(scene))
        return chooseTraced(scene, width, height, beyond, exponent, device);
    const FloatConditioning c = assessFloatConditioning(scene, width, height, exponent);
    const bool has_double = deviceSupportsDouble(device);
    std::ostringstream size;
    size << width << "x" << height;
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
