// The scene in the device's memory, as the frame kernels read it: the camera, spheres,
// lights and mirrors in the program's real type, the extended path's remainders, and which
// spheres take that path at the current camera and size.
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/conditioning.h"
#include "host/render/frame_kernels.h"
#include "host/render/program_config.h"
#include "host/scene/scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace rc {

class SceneBuffers {
public:
    // Uploads `scene` and binds it to `kernels`; throws RuntimeFailure where its spheres, or
    // its BVH, do not fit one allocation of `device` (of `max_allocation` bytes, if not 0).
    SceneBuffers(const cl::Context& context, const cl::Device& device, const Scene& scene,
                 const ProgramConfig& config, std::size_t max_allocation, FrameKernels& kernels);

    // A new eye and viewport: the camera blocks only.
    void setCamera(const cl::CommandQueue& queue, const Camera& camera);

    // Which spheres take the extended path at this camera and size (those beyond float, or
    // all of them), for a program that has it; nothing otherwise.
    void markExtended(const cl::CommandQueue& queue, int width, int height, ExtendedSpheres which,
                      EditedSphereExponent exponent, FrameKernels& kernels);

    const Scene& scene() const { return scene_; }
    // the marks of the last markExtended (empty: none marked)
    const std::vector<bool>& extendedMarks() const { return extended_marks_; }
    std::size_t extendedCount() const;

private:
    template <class Real> void upload(FrameKernels& kernels);
    // Throws RuntimeFailure naming `what` where `bytes` exceed the largest allocation.
    void checkFits(std::size_t bytes, const std::string& what) const;
    void uploadBvh(FrameKernels& kernels);
    void uploadLightLists(FrameKernels& kernels);
    void uploadShadowCasters(FrameKernels& kernels);
    void uploadRemainders(FrameKernels& kernels);
    void setExtendedList(const std::vector<std::uint32_t>& spheres, FrameKernels& kernels);

    cl::Context context_;
    cl::Device device_;
    Scene scene_; // as given, with the camera setCamera last set
    ProgramConfig config_;
    std::size_t max_allocation_;
    cl::Buffer camera_, spheres_, lights_;
    cl::Buffer mirrors_; // each sphere's kr, for a tracing program (kernels/trace.cl)
    cl::Buffer bvh_nodes_, bvh_spheres_;       // its BVH, where it walks one (kernels/bvh.cl)
    cl::Buffer light_offsets_, light_entries_; // the point lights' cell lists, where it has them
    cl::Buffer caster_offsets_, casters_;      // each light's casters, where it has no BVH
    cl::Buffer camera_lo_, spheres_lo_, lights_lo_; // the extended path's (SceneRemainders)
    std::vector<bool> extended_marks_;
    cl::Buffer extended_spheres_; // their indices, for the all-spheres kernel
};

} // namespace rc
