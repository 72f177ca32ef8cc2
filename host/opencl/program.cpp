#include "host/opencl/program.h"

#include "host/errors.h"
#include "host/opencl/device.h"
#include "host/opencl/kernel_path.h"
#include "host/opencl/kernel_source.h"
#include "host/opencl/pocl_cache.h"
#include "host/opencl/stable_hash.h"
#include "host/render/highlight_floor.h"

#include "kernels/raycaster_types.h"

#include <algorithm>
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

std::string extendedPathName(ExtendedPath p)
{
    switch (p) {
    case ExtendedPath::FloatFloat:
        return "float-float";
    case ExtendedPath::Fp64:
        return "fp64";
    case ExtendedPath::None:
        break;
    }
    return "none";
}

bool isSupportedLaneCount(unsigned lanes)
{
    return lanes == 1 || lanes == 2 || lanes == 4 || lanes == 8 || lanes == 16;
}

namespace {

// The largest supported lane count not above `width`.
unsigned laneCountFor(cl_uint width)
{
    unsigned lanes = 1;
    while (lanes * 2 <= width && lanes * 2 <= kMaxLanes)
        lanes *= 2;
    return lanes;
}

} // namespace

unsigned startingLaneGuess(const cl::Device& device, KernelArithmetic arithmetic)
{
    if (device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU) {
        const bool fp64 = arithmetic == KernelArithmetic::Double;
        return laneCountFor(fp64 ? device.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_DOUBLE>()
                                 : device.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT>());
    }
    return kCpuLaneGuess;
}

namespace {

// Bytes of the camera block, the spheres and the lights in the kernels' layout.
struct SceneBytes {
    std::size_t camera, spheres, lights;
};

SceneBytes sceneBytes(const Scene& scene, KernelArithmetic arithmetic)
{
    const bool fp64 = arithmetic == KernelArithmetic::Double;
    const std::size_t lights = std::max<std::size_t>(1, lightsOf<DirectionalLight>(scene).size() +
                                                            lightsOf<PointLight>(scene).size());
    return {fp64 ? sizeof(rc_camera_f64) : sizeof(rc_camera_f32),
            scene.spheres.size() * (fp64 ? sizeof(rc_sphere_f64) : sizeof(rc_sphere_f32)),
            lights * (fp64 ? sizeof(rc_light_f64) : sizeof(rc_light_f32))};
}

// __constant for each array while the camera and what else is there still fit the
// device's constant memory (CL_DEVICE_MAX_CONSTANT_BUFFER_SIZE; NVIDIA's is 64 KiB).
void placeSceneArrays(ProgramConfig& c, const SceneBytes& bytes, std::size_t limit)
{
    c.lights_in_constant = bytes.camera + bytes.lights <= limit;
    const std::size_t lights_there = c.lights_in_constant ? bytes.lights : 0;
    c.spheres_in_constant = bytes.camera + lights_there + bytes.spheres <= limit;
}

} // namespace

ProgramConfig configureProgram(const Scene& scene, const cl::Device& device,
                               const ProgramRequest& request)
{
    const KernelArithmetic arithmetic = request.arithmetic;
    unsigned lanes = request.lanes;
    if (arithmetic == KernelArithmetic::Double && !deviceSupportsDouble(device))
        throw RuntimeFailure("fp64 is needed, and " + device.getInfo<CL_DEVICE_NAME>() +
                             " does not have it");
    if (request.extended != ExtendedPath::None && arithmetic != KernelArithmetic::Float)
        throw UsageError("the extended path is for the precise float kernel, not " +
                         arithmeticName(arithmetic));
    if (request.extended == ExtendedPath::Fp64 && !deviceSupportsDouble(device))
        throw RuntimeFailure("the fp64 extended path needs fp64, and " +
                             device.getInfo<CL_DEVICE_NAME>() + " does not have it");
    ProgramConfig c;
    c.arithmetic = arithmetic;
    c.extended = request.extended;
    c.fused_multiply_add = (device.getInfo<CL_DEVICE_SINGLE_FP_CONFIG>() & CL_FP_FMA) != 0;
    c.mask_reductions = isPoclPlatform(
        cl::Platform(device.getInfo<CL_DEVICE_PLATFORM>()).getInfo<CL_PLATFORM_NAME>());
    if (lanes == 0)
        lanes = startingLaneGuess(device, arithmetic);
    if (!isSupportedLaneCount(lanes))
        throw UsageError("lane count " + std::to_string(lanes) + "; allowed: 1, 2, 4, 8 or 16");
    c.lanes = lanes;
    c.tile = request.tile;
    c.avx512_allowed = request.avx512 && avx512AllowedBy(processEnvironment());
    // Unrolling copies the extended path into every iteration: its build time, not speed.
    const bool unroll =
        scene.spheres.size() <= kMaxUnrolledSpheres && c.extended == ExtendedPath::None;
    c.unrolled_spheres = unroll ? unsigned(scene.spheres.size()) : 0;
    c.directional_count = unsigned(lightsOf<DirectionalLight>(scene).size());
    c.point_count = unsigned(lightsOf<PointLight>(scene).size());
    c.highlight_floor_log2 = highlightFloorLog2(scene);
    const std::size_t limit =
        request.constant_memory_limit
            ? request.constant_memory_limit
            : std::size_t(device.getInfo<CL_DEVICE_MAX_CONSTANT_BUFFER_SIZE>());
    placeSceneArrays(c, sceneBytes(scene, arithmetic), limit);
    return c;
}

std::string buildOptions(const ProgramConfig& config)
{
    std::ostringstream o;
    o << "-DRC_LANES=" << config.lanes
      << " -DRC_USE_DOUBLE=" << (config.arithmetic == KernelArithmetic::Double ? 1 : 0)
      << " -DRC_FAST=" << (config.arithmetic == KernelArithmetic::FastFloat ? 1 : 0)
      << " -DRC_EXTENDED=" << static_cast<int>(config.extended)
      << " -DRC_FMA=" << (config.fused_multiply_add ? 1 : 0)
      << " -DRC_MASK_REDUCTIONS=" << (config.mask_reductions ? 1 : 0)
      << " -DRC_DIRECTIONAL_COUNT=" << config.directional_count
      << " -DRC_POINT_COUNT=" << config.point_count
      << " -DRC_SPHERES_CONSTANT=" << (config.spheres_in_constant ? 1 : 0)
      << " -DRC_LIGHTS_CONSTANT=" << (config.lights_in_constant ? 1 : 0)
      << " -DRC_TILE_WIDTH=" << config.tile.width << " -DRC_TILE_HEIGHT=" << config.tile.height
      << " -DRC_HIGHLIGHT_FLOOR_LOG2=" << config.highlight_floor_log2;
    if (config.unrolled_spheres > 0)
        o << " -DRC_SPHERE_COUNT=" << config.unrolled_spheres;
    if (!config.avx512_allowed)
        o << " -DRC_AVX512=0";
    return o.str();
}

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
        // PoCL fails the build, with a log that does not say why, when it cannot write
        // the kernel source into its cache folder.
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
                          const ProgramConfig& config, const ProgramCache& cache)
{
    const std::string options = buildOptions(config);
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
