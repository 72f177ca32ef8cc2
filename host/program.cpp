#include "host/program.h"

#include "host/device.h"
#include "host/errors.h"
#include "host/kernel_source.h"

#include <sstream>

namespace rc {

std::string arithmeticName(KernelArithmetic a)
{
    switch (a) {
    case KernelArithmetic::FastFloat:
        return "fast float";
    case KernelArithmetic::Double:
        return "fp64";
    case KernelArithmetic::Float:
        break;
    }
    return "float";
}

namespace {

bool isSupportedLaneCount(unsigned lanes)
{
    return lanes == 1 || lanes == 2 || lanes == 4 || lanes == 8 || lanes == 16;
}

// The largest supported lane count not above `preferred`.
unsigned laneCountFor(cl_uint preferred)
{
    unsigned lanes = 1;
    while (lanes * 2 <= preferred && lanes * 2 <= kMaxLanes)
        lanes *= 2;
    return lanes;
}

} // namespace

ProgramConfig configureProgram(const Scene& scene, const cl::Device& device,
                               KernelArithmetic arithmetic, unsigned lanes)
{
    if (arithmetic == KernelArithmetic::Double && !deviceSupportsDouble(device))
        throw RuntimeFailure("fp64 is needed, and " + device.getInfo<CL_DEVICE_NAME>() +
                             " does not have it");
    ProgramConfig c;
    c.arithmetic = arithmetic;
    if (lanes == 0) {
        // GPUs report 1 and are fastest scalar; CPUs report their SIMD width.
        const cl_uint preferred = arithmetic == KernelArithmetic::Double
                                      ? device.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_DOUBLE>()
                                      : device.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT>();
        lanes = laneCountFor(preferred);
    }
    if (!isSupportedLaneCount(lanes))
        throw UsageError("lane count " + std::to_string(lanes) + "; allowed: 1, 2, 4, 8 or 16");
    c.lanes = lanes;
    c.sphere_count = unsigned(scene.spheres.size());
    c.directional_count = unsigned(lightsOf<DirectionalLight>(scene).size());
    c.point_count = unsigned(lightsOf<PointLight>(scene).size());
    return c;
}

std::string buildOptions(const ProgramConfig& config)
{
    std::ostringstream o;
    o << "-DRC_LANES=" << config.lanes
      << " -DRC_USE_DOUBLE=" << (config.arithmetic == KernelArithmetic::Double ? 1 : 0)
      << " -DRC_FAST=" << (config.arithmetic == KernelArithmetic::FastFloat ? 1 : 0)
      << " -DRC_SPHERE_COUNT=" << config.sphere_count
      << " -DRC_DIRECTIONAL_COUNT=" << config.directional_count
      << " -DRC_POINT_COUNT=" << config.point_count;
    if (config.arithmetic == KernelArithmetic::FastFloat)
        o << " -cl-fast-relaxed-math";
    return o.str();
}

cl::Program buildProgram(const cl::Context& context, const cl::Device& device,
                         const ProgramConfig& config)
{
    const std::string options = buildOptions(config);
    cl::Program program(context, kernelSource());
    try {
        program.build({device}, options.c_str());
    } catch (const cl::Error& e) {
        if (e.err() != CL_BUILD_PROGRAM_FAILURE && e.err() != CL_INVALID_BUILD_OPTIONS)
            throw;
        std::ostringstream msg;
        msg << "kernel build failed with " << clStatusName(e.err()) << "\n  options: " << options;
        for (const auto& dev : context.getInfo<CL_CONTEXT_DEVICES>())
            msg << "\n  build log for " << dev.getInfo<CL_DEVICE_NAME>() << ":\n"
                << program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(dev);
        throw RuntimeFailure(msg.str());
    }
    return program;
}

} // namespace rc
