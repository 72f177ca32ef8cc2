#include "host/opencl/program.h"

#include "host/errors.h"
#include "host/opencl/kernel_source.h"
#include "host/opencl/pocl_cache.h"
#include "host/opencl/stable_hash.h"

#include <optional>
#include <sstream>

namespace rc {

std::string programCacheKey(const cl::Device& device, const std::string& options)
{
    const cl::Platform platform(device.getInfo<CL_DEVICE_PLATFORM>());
    std::ostringstream key;
    key << platform.getInfo<CL_PLATFORM_NAME>() << " | " << platform.getInfo<CL_PLATFORM_VERSION>()
        << " | " << device.getInfo<CL_DEVICE_NAME>() << " | " << device.getInfo<CL_DRIVER_VERSION>()
        << " | " << options << " | source " << std::hex << stableHash(kernelSource());
    return key.str();
}

namespace {

// The cached binary built, or nullopt where there is none or the driver refuses it (a
// driver update the version string did not show, a damaged file).
std::optional<cl::Program> programFromCache(const cl::Context& context, const cl::Device& device,
                                            const std::string& options, const ProgramCache& cache,
                                            const std::string& key, std::string& note)
{
    auto binary = cache.load(key, &note);
    if (!binary)
        return std::nullopt;
    try {
        cl::Program program(context, {device}, cl::Program::Binaries{std::move(*binary)});
        program.build({device}, options.c_str());
        std::vector<cl::Kernel> kernels; // a binary that builds may still make no kernels
        program.createKernels(&kernels);
        if (kernels.empty())
            return std::nullopt;
        return program;
    } catch (const cl::Error&) {
        return std::nullopt;
    }
}

cl::Program programFromSource(const cl::Context& context, const cl::Device& device,
                              const std::string& options)
{
    cl::Program program(context, kernelSource());
    try {
        program.build({device}, options.c_str());
    } catch (const cl::Error& e) {
        if (e.err() != CL_BUILD_PROGRAM_FAILURE && e.err() != CL_INVALID_BUILD_OPTIONS)
            throw;
        std::ostringstream msg;
        msg << "kernel build failed with " << clStatusName(e.err());
        // Workaround (PoCL 3.1): it fails the build, with a log that does not say why,
        // when it cannot write the kernel source into its cache folder.
        const cl::Platform platform(device.getInfo<CL_DEVICE_PLATFORM>());
        if (isPoclPlatform(platform.getInfo<CL_PLATFORM_NAME>()))
            if (const auto problem = poclCacheProblem())
                msg << "\n  " << *problem;
        msg << "\n  options: " << options;
        for (const auto& dev : context.getInfo<CL_CONTEXT_DEVICES>())
            msg << "\n  build log for " << dev.getInfo<CL_DEVICE_NAME>() << ":\n"
                << program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(dev);
        throw RuntimeFailure(msg.str());
    }
    return program;
}

} // namespace

bool programCacheKeeps(const cl::Device& device)
{
    const cl::Platform platform(device.getInfo<CL_DEVICE_PLATFORM>());
    return !isPoclPlatform(platform.getInfo<CL_PLATFORM_NAME>()) ||
           !poclKeepsKernels(processEnvironment());
}

BuiltProgram buildProgram(const cl::Context& context, const cl::Device& device,
                          const std::string& options, const ProgramCache& cache)
{
    if (!cache.enabled() || !programCacheKeeps(device))
        return {programFromSource(context, device, options), false, ""};
    const std::string key = programCacheKey(device, options);
    std::string note;
    if (auto cached = programFromCache(context, device, options, cache, key, note))
        return {std::move(*cached), true, note};
    cl::Program program = programFromSource(context, device, options);
    try { // keeping the binary is optional: a driver that cannot hand it back still renders
        const auto binaries = program.getInfo<CL_PROGRAM_BINARIES>();
        if (binaries.size() == 1)
            cache.store(key, binaries.front());
    } catch (const cl::Error&) {
    }
    return {program, false, note};
}

} // namespace rc
