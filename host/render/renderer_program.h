// The program a renderer runs: configured for the scene and device (program_config.h),
// with the launch shape the launch cache measured where none was asked for, and built or
// taken from the program cache.
#pragma once

#include "host/opencl/kernel_path.h"
#include "host/opencl/opencl.h"
#include "host/render/launch_shape.h"
#include "host/render/program_config.h"
#include "host/scene/scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rc {

struct RendererOptions;

// Where the lane count of a renderer came from.
enum class LaneSource {
    Asked,    // RendererOptions::lanes
    Measured, // the launch cache: lane tuning timed it on this device
    Guessed,  // startingLaneGuess(), nothing measured yet
};

struct RendererProgram {
    ProgramConfig config;
    LaneSource lane_source = LaneSource::Asked;
    std::optional<GroupShape> group; // asked for or measured; none: the default
    cl::Program program;
    bool from_cache = false; // not compiled this time
    KernelPath kernel_path = KernelPath::Portable;
    std::vector<std::string> cache_notes; // entries found but not used, a line each
};

RendererProgram buildRendererProgram(const cl::Context& context, const cl::Device& device,
                                     const Scene& scene, const RendererOptions& options);

} // namespace rc
