// Turning a scene's structure and a device's abilities into a built OpenCL program.
#pragma once

#include "host/opencl.h"
#include "host/precision.h"
#include "host/scene.h"

#include <string>

namespace rc {

// Everything the program is specialised on. Per-frame values (sphere 1's ksm/ksp, the
// image size) are kernel arguments instead, so changing them never rebuilds.
struct ProgramConfig {
    unsigned lanes = 1; // pixels per work-item, 1/2/4/8/16
    KernelArithmetic arithmetic = KernelArithmetic::Float;
    unsigned sphere_count = 1;
    unsigned directional_count = 0;
    unsigned point_count = 0;

    bool operator==(const ProgramConfig&) const = default;
};

inline constexpr unsigned kMaxLanes = 16;

// The configuration for `scene` on `device`. `lanes` 0 picks the device's preferred
// vector width; Double throws RuntimeFailure where the device has no fp64.
ProgramConfig configureProgram(const Scene& scene, const cl::Device& device,
                               KernelArithmetic arithmetic, unsigned lanes);

// "-DRC_LANES=16 -DRC_USE_DOUBLE=0 ..." (plus -cl-fast-relaxed-math for FastFloat)
std::string buildOptions(const ProgramConfig& config);

// Builds the kernels for `device`. On failure throws RuntimeFailure whose message holds
// the options and every device's build log.
cl::Program buildProgram(const cl::Context& context, const cl::Device& device,
                         const ProgramConfig& config);

} // namespace rc
