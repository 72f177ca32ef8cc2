#include "host/render/program_config.h"

#include "host/accel/light_lists.h"
#include "host/errors.h"
#include "host/opencl/device.h"
#include "host/opencl/kernel_path.h"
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

bool castsPointShadows(const Scene& scene)
{
    const auto points = lightsOf<PointLight>(scene);
    return std::any_of(points.begin(), points.end(), [](const PointLight& l) { return l.shadows; });
}

} // namespace

ProgramConfig configureProgram(const Scene& scene, const cl::Device& device,
                               const ProgramRequest& request)
{
    const KernelArithmetic arithmetic = request.arithmetic;
    unsigned lanes = request.lanes;
    const bool traced = castsShadows(scene) || reflects(scene);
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
    c.traced = traced;
    c.shadows = traced && castsShadows(scene);
    c.edited_sphere = scene.edited_sphere;
    c.max_depth = reflects(scene) ? unsigned(scene.max_depth) : 0;
    c.bvh = traced &&
            (request.secondary == SecondaryRays::Bvh ||
             (request.secondary == SecondaryRays::Auto && scene.spheres.size() >= kBvhFromSpheres));
    c.light_lists = traced && castsPointShadows(scene) &&
                    (request.shadow_lists == ShadowLists::On ||
                     (request.shadow_lists == ShadowLists::Auto &&
                      scene.spheres.size() >= kLightListsFromSpheres));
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
    if (config.edited_sphere != 0) // sphere 1, the kernels' default, builds what it built before
        o << " -DRC_EDITED_SPHERE=" << config.edited_sphere;
    if (config.unrolled_spheres > 0)
        o << " -DRC_SPHERE_COUNT=" << config.unrolled_spheres;
    if (!config.avx512_allowed)
        o << " -DRC_AVX512=0";
    if (config.traced) // a scene without shadows or mirrors builds no tracing code
        o << " -DRC_TRACE=1 -DRC_MAX_DEPTH=" << config.max_depth
          << " -DRC_BVH=" << (config.bvh ? 1 : 0) << " -DRC_SHADOWS=" << (config.shadows ? 1 : 0);
    if (config.light_lists)
        o << " -DRC_LIGHT_LISTS=1";
    return o.str();
}

BinningTolerance binningToleranceFor(KernelArithmetic arithmetic)
{
    return arithmetic == KernelArithmetic::FastFloat ? BinningTolerance::textbookFloat()
                                                     : BinningTolerance::wellConditionedFloat();
}

} // namespace rc
