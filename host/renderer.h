// Runs the frame kernel: one program per scene structure and device, buffers per image
// size, and per frame only sphere 1's ksm/ksp and the output.
#pragma once

#include "host/device.h"
#include "host/image.h"
#include "host/opencl.h"
#include "host/program.h"
#include "host/scene.h"

#include <string>

namespace rc {

struct RendererOptions {
    KernelArithmetic arithmetic = KernelArithmetic::Float;
    unsigned lanes = 0; // 0: the device's preferred float vector width
};

class Renderer {
public:
    Renderer(const cl::Device& device, const Scene& scene, const RendererOptions& options = {});

    // Sphere 1's metalness and Phong exponent for the frames that follow; no rebuild.
    void setFirstSphereMaterial(double ksm, double ksp);

    // The eye and viewport for the frames that follow (the viewer fits the viewport to the
    // window's shape); a small buffer write, no rebuild.
    void setCamera(const Camera& camera);

    // Renders a width x height frame into `out` (resized as needed) and waits for it.
    void render(int width, int height, Image& out);

    const ProgramConfig& config() const { return config_; }
    const cl::Device& device() const { return device_; }

private:
    void allocateFor(int width, int height);
    void bindFrame(Image& out);
    void readBound(Image& out);
    void readPadded(Image& out);
    void enqueueFrame(unsigned height);

    cl::Device device_;
    cl::Context context_;
    cl::CommandQueue queue_;
    ProgramConfig config_;
    cl::Program program_;
    cl::Kernel kernel_;
    template <class Real> void uploadScene();
    void uploadCamera();

    Scene scene_; // as given, with the camera setCamera last set
    cl::Buffer camera_, spheres_, lights_;
    cl::Buffer pixels_; // the device's own, or a CL_MEM_USE_HOST_PTR over bound_frame_
    const std::uint8_t* bound_frame_ = nullptr;
    int width_ = 0, height_ = 0;
    unsigned row_pitch_ = 0; // pixels per row in the device buffer, a multiple of the lanes
};

} // namespace rc
