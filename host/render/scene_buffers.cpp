#include "host/render/scene_buffers.h"

#include "host/accel/bvh.h"
#include "host/accel/light_lists.h"
#include "host/accel/shadow_casters.h"
#include "host/errors.h"
#include "host/opencl/read_only_buffer.h"
#include "host/render/scene_layout.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <string>

namespace rc {

SceneBuffers::SceneBuffers(const cl::Context& context, const cl::Device& device, const Scene& scene,
                           const ProgramConfig& config, std::size_t max_allocation,
                           FrameKernels& kernels)
    : context_(context), device_(device), scene_(scene), config_(config),
      max_allocation_(max_allocation ? max_allocation
                                     : std::size_t(device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>()))
{
    if (config_.arithmetic == KernelArithmetic::Double)
        upload<double>(kernels);
    else
        upload<float>(kernels);
    uploadRemainders(kernels);
    kernels.set(kArgSphereCount, cl_uint(scene_.spheres.size()));
}

template <class Real> void SceneBuffers::upload(FrameKernels& kernels)
{
    DeviceScene<Real> laid_out = layOutScene<Real>(scene_);
    checkFits(sizeof(laid_out.spheres[0]) * laid_out.spheres.size(),
              "the scene's " + std::to_string(laid_out.spheres.size()) + " spheres need");
    camera_ = cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(laid_out.camera),
                         &laid_out.camera);
    spheres_ = readOnlyBuffer(context_, laid_out.spheres);
    lights_ = readOnlyBuffer(context_, laid_out.lights);
    // a program that does not trace never reads it
    mirrors_ = readOnlyBuffer(context_, laid_out.mirrors);
    kernels.set(kArgCamera, camera_);
    kernels.set(kArgSpheres, spheres_);
    kernels.set(kArgLights, lights_);
    kernels.set(kArgMirrors, mirrors_);
    uploadBvh(kernels);
    uploadLightLists(kernels);
    uploadShadowCasters(kernels);
}

void SceneBuffers::checkFits(std::size_t bytes, const std::string& what) const
{
    if (bytes <= max_allocation_)
        return;
    constexpr double kMiB = 1 << 20;
    std::ostringstream message;
    message << what << " " << std::fixed << std::setprecision(1) << double(bytes) / kMiB
            << " MiB, more than this device allocates at once (" << double(max_allocation_) / kMiB
            << " MiB)";
    throw RuntimeFailure(message.str());
}

// The secondary rays' BVH, camera-independent: built once per scene, where the program walks
// one (placeholders otherwise, since every entry kernel takes it).
void SceneBuffers::uploadBvh(FrameKernels& kernels)
{
    Bvh bvh;
    if (config_.bvh) {
        checkFits(bvhBytesFor(scene_.spheres.size()), "the BVH of the scene's " +
                                                          std::to_string(scene_.spheres.size()) +
                                                          " spheres needs up to");
        bvh = buildBvh(scene_.spheres);
    }
    bvh_nodes_ = readOnlyBuffer(context_, bvh.nodes);
    bvh_spheres_ = readOnlyBuffer(context_, bvh.spheres);
    kernels.set(kArgBvhNodes, bvh_nodes_);
    kernels.set(kArgBvhSpheres, bvh_spheres_);
}

// The point lights' cell lists for shadow rays, camera-independent like the BVH
// (placeholders where the program has none).
void SceneBuffers::uploadLightLists(FrameKernels& kernels)
{
    LightLists lists;
    if (config_.light_lists) {
        // a light whose lists would not fit one allocation keeps the other query
        lists = buildLightLists(scene_, max_allocation_);
        checkFits(lists.offsets.size() * sizeof(lists.offsets[0]),
                  "the shadow lists' cells of the scene's point lights need");
    }
    light_offsets_ = readOnlyBuffer(context_, lists.offsets);
    light_entries_ = readOnlyBuffer(context_, lists.entries);
    kernels.set(kArgLightOffsets, light_offsets_);
    kernels.set(kArgLightEntries, light_entries_);
}

// The spheres that can hide each light from another, for a tracing program's all-spheres
// shadow rays (placeholders where it walks the BVH or does not trace).
void SceneBuffers::uploadShadowCasters(FrameKernels& kernels)
{
    ShadowCasters casters;
    if (config_.shadows && !config_.bvh)
        casters = findShadowCasters(scene_);
    caster_offsets_ = readOnlyBuffer(context_, casters.offsets);
    casters_ = readOnlyBuffer(context_, casters.spheres);
    kernels.set(kArgCasterOffsets, caster_offsets_);
    kernels.set(kArgCasters, casters_);
}

// The extended path's inputs, no sphere marked yet: the marks follow per camera and size
// (markExtended).
void SceneBuffers::uploadRemainders(FrameKernels& kernels)
{
    const SceneRemainders lo = layOutRemainders(scene_, {});
    camera_lo_ = cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(lo.camera),
                            const_cast<rc_camera_lo*>(&lo.camera));
    spheres_lo_ = readOnlyBuffer(context_, lo.spheres);
    lights_lo_ = readOnlyBuffer(context_, lo.lights);
    kernels.set(kArgCameraLo, camera_lo_);
    kernels.set(kArgSpheresLo, spheres_lo_);
    kernels.set(kArgLightsLo, lights_lo_);
    setExtendedList({}, kernels);
}

// The all-spheres kernel's list of the spheres on the extended path.
void SceneBuffers::setExtendedList(const std::vector<std::uint32_t>& spheres, FrameKernels& kernels)
{
    extended_spheres_ = readOnlyBuffer(context_, spheres);
    kernels.set(kArgExtendedSpheres, extended_spheres_);
    kernels.set(kArgExtendedCount, cl_uint(spheres.size()));
}

void SceneBuffers::markExtended(const cl::CommandQueue& queue, int width, int height,
                                ExtendedSpheres which, EditedSphereExponent exponent,
                                FrameKernels& kernels)
{
    if (config_.extended == ExtendedPath::None)
        return;
    extended_marks_ = which == ExtendedSpheres::Every
                          ? std::vector<bool>(scene_.spheres.size(), true)
                          : spheresBeyondFloat(scene_, width, height, exponent);
    const SceneRemainders lo = layOutRemainders(scene_, extended_marks_);
    queue.enqueueWriteBuffer(spheres_lo_, CL_TRUE, 0, sizeof(rc_sphere_lo) * lo.spheres.size(),
                             lo.spheres.data());
    std::vector<std::uint32_t> marked;
    for (std::size_t k = 0; k < extended_marks_.size(); ++k)
        if (extended_marks_[k])
            marked.push_back(std::uint32_t(k));
    setExtendedList(marked, kernels);
}

std::size_t SceneBuffers::extendedCount() const
{
    return std::size_t(std::count(extended_marks_.begin(), extended_marks_.end(), true));
}

void SceneBuffers::setCamera(const cl::CommandQueue& queue, const Camera& camera)
{
    scene_.camera = camera;
    auto write = [&](const auto& block) {
        queue.enqueueWriteBuffer(camera_, CL_TRUE, 0, sizeof(block), &block);
    };
    if (config_.arithmetic == KernelArithmetic::Double)
        write(layOutCamera<double>(scene_));
    else
        write(layOutCamera<float>(scene_));
    const rc_camera_lo lo = layOutCameraRemainders(scene_);
    queue.enqueueWriteBuffer(camera_lo_, CL_TRUE, 0, sizeof(lo), &lo);
}

} // namespace rc
