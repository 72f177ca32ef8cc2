// Values a float kernel cannot hold: the range half of "is float enough" (the rounding
// half is conditioning.h). The kernel squares lengths and multiplies up to three colour
// factors, so lengths must keep their squares, and colour factors their triple products,
// inside float's range; a Phong exponent must not underflow to 0 (pow(0, 0) is 1, and
// pow(0, 1e-46) is 0) nor overflow.
#pragma once

#include "host/scene/scene.h"

#include <optional>
#include <string>

namespace rc {

inline constexpr double kMaxFloatLength = 1e18;  // coordinates and radii: squares <= 1e36
inline constexpr double kMinFloatRadius = 1e-18; // its square is still a normal float
inline constexpr double kMaxFloatFactor = 1e12;  // colours and ka/kd/ks: triples <= 1e36
inline constexpr double kMinFloatExponent = 1.17549435e-38; // FLT_MIN: ksp in (0, it) is 0
inline constexpr double kMaxFloatExponent = 3.40282347e38;  // FLT_MAX

struct FloatRangeProblem {
    std::string field; // "spheres[0].radius"
    double value = 0;
    std::string reason;  // "its square overflows float"
    std::string allowed; // "[1e-18, 1e18]"
};

// The first value of `scene` beyond what a float kernel can hold, or nullopt.
std::optional<FloatRangeProblem> floatRangeProblem(const Scene& scene);

// "spheres[0].radius = 1e20 is beyond float: its square leaves float's range (allowed in
// float: [1e-18, 1e18])"
std::string describe(const FloatRangeProblem& problem);

} // namespace rc
