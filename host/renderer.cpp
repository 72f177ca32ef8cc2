#include "host/renderer.h"

#include "host/errors.h"
#include "host/scene_layout.h"

#include <cmath>
#include <cstring>

namespace rc {

namespace {

enum KernelArg : cl_uint {
    kArgCamera,
    kArgSpheres,
    kArgLights,
    kArgFirstKsm,
    kArgFirstKsp,
    kArgWidth,
    kArgHeight,
    kArgRowPitch,
    kArgPixels,
};

template <class T>
cl::Buffer constantBuffer(const cl::Context& context, const std::vector<T>& items)
{
    // OpenCL has no empty buffers: a scene without lights of a kind still gets one slot.
    std::vector<T> data = items.empty() ? std::vector<T>(1) : items;
    return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(T) * data.size(),
                      data.data());
}

unsigned roundUp(unsigned value, unsigned multiple)
{
    return (value + multiple - 1) / multiple * multiple;
}

constexpr unsigned kCpuGroupWidth = 8; // work-items (each RC_LANES pixels wide)
constexpr unsigned kCpuGroupHeight = 1;

} // namespace

Renderer::Renderer(const cl::Device& device, const Scene& scene, const RendererOptions& options)
    : device_(device), context_(device), queue_(context_, device), scene_(scene)
{
    config_ = configureProgram(scene, device, options.arithmetic, options.lanes);
    program_ = buildProgram(context_, device_, config_);
    kernel_ = cl::Kernel(program_, RC_KERNEL_NAME);

    if (config_.arithmetic == KernelArithmetic::Double)
        uploadScene<double>();
    else
        uploadScene<float>();
    kernel_.setArg(kArgCamera, camera_);
    kernel_.setArg(kArgSpheres, spheres_);
    kernel_.setArg(kArgLights, lights_);
    setFirstSphereMaterial(scene.spheres.front().material.ksm, scene.spheres.front().material.ksp);
}

void Renderer::setFirstSphereMaterial(double ksm, double ksp)
{
    if (!(ksm >= 0 && ksm <= 1))
        throw UsageError("ksm " + std::to_string(ksm) + "; allowed: [0, 1]");
    if (!(std::isfinite(ksp) && ksp >= 0))
        throw UsageError("ksp " + std::to_string(ksp) + "; allowed: finite and >= 0");
    kernel_.setArg(kArgFirstKsm, float(ksm));
    kernel_.setArg(kArgFirstKsp, float(ksp));
}

template <class Real> void Renderer::uploadScene()
{
    DeviceScene<Real> laid_out = layOutScene<Real>(scene_);
    camera_ = cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(laid_out.camera),
                         &laid_out.camera);
    spheres_ = constantBuffer(context_, laid_out.spheres);
    lights_ = constantBuffer(context_, laid_out.lights);
}

void Renderer::uploadCamera()
{
    auto write = [this](const auto& camera) {
        queue_.enqueueWriteBuffer(camera_, CL_TRUE, 0, sizeof(camera), &camera);
    };
    if (config_.arithmetic == KernelArithmetic::Double)
        write(layOutCamera<double>(scene_));
    else
        write(layOutCamera<float>(scene_));
}

void Renderer::setCamera(const Camera& camera)
{
    scene_.camera = camera;
    uploadCamera();
}

void Renderer::allocateFor(int width, int height)
{
    const unsigned pitch = roundUp(unsigned(width), config_.lanes);
    const std::size_t bytes = std::size_t(pitch) * std::size_t(height) * kBytesPerPixel;
    const auto max_alloc = device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
    if (bytes > max_alloc)
        throw RuntimeFailure("a " + std::to_string(width) + "x" + std::to_string(height) +
                             " frame needs " + std::to_string(bytes >> 20) +
                             " MiB, more than this device allocates at once (" +
                             std::to_string(max_alloc >> 20) + " MiB)");
    width_ = width;
    height_ = height;
    row_pitch_ = pitch;
    bound_frame_ = nullptr;
    // Rows padded to the lanes cannot be the frame's own: render into the device's memory.
    pixels_ =
        pitch == unsigned(width) ? cl::Buffer() : cl::Buffer(context_, CL_MEM_WRITE_ONLY, bytes);
    kernel_.setArg(kArgWidth, cl_uint(width));
    kernel_.setArg(kArgHeight, cl_uint(height));
    kernel_.setArg(kArgRowPitch, cl_uint(pitch));
    if (pixels_())
        kernel_.setArg(kArgPixels, pixels_);
}

// Where the device's rows are the frame's rows, the kernel writes into the frame's own
// memory through a CL_MEM_USE_HOST_PTR buffer, and reading back is a map: no copy on a
// CPU device (the frame is page-aligned for that), the same transfer as a read on a GPU.
void Renderer::bindFrame(Image& out)
{
    if (bound_frame_ == out.rgba.data())
        return;
    pixels_ = cl::Buffer(context_, CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, out.rgba.size(),
                         out.rgba.data());
    kernel_.setArg(kArgPixels, pixels_);
    bound_frame_ = out.rgba.data();
}

void Renderer::readBound(Image& out)
{
    const std::size_t bytes = out.rgba.size();
    void* mapped = queue_.enqueueMapBuffer(pixels_, CL_TRUE, CL_MAP_READ, 0, bytes);
    if (mapped != out.rgba.data()) // allowed by the specification, not seen on PoCL
        std::memcpy(out.rgba.data(), mapped, bytes);
    queue_.enqueueUnmapMemObject(pixels_, mapped);
    queue_.finish();
}

void Renderer::readPadded(Image& out)
{
    const std::size_t row_bytes = std::size_t(out.width) * kBytesPerPixel;
    const std::array<cl::size_type, 3> origin{0, 0, 0};
    const std::array<cl::size_type, 3> region{row_bytes, cl::size_type(out.height), 1};
    queue_.enqueueReadBufferRect(pixels_, CL_TRUE, origin, origin, region,
                                 std::size_t(row_pitch_) * kBytesPerPixel, 0, row_bytes, 0,
                                 out.rgba.data());
}

// On a CPU device (lanes > 1) the work-group is fixed, so that PoCL compiles one
// work-group function for every image size (about 150 ms each time it meets a new
// local size; a resizing window would pay it per size) and the global size is padded
// to it; the kernel skips work-items past the image. Measured at 512x512 and 3840x2160,
// 8x1 is as fast as PoCL's own choice. GPUs keep the driver's choice.
void Renderer::enqueueFrame(unsigned height)
{
    const unsigned columns = row_pitch_ / config_.lanes;
    if (config_.lanes == 1) {
        queue_.enqueueNDRangeKernel(kernel_, cl::NullRange, cl::NDRange(columns, height),
                                    cl::NullRange);
        return;
    }
    const cl::NDRange global(roundUp(columns, kCpuGroupWidth), roundUp(height, kCpuGroupHeight));
    queue_.enqueueNDRangeKernel(kernel_, cl::NullRange, global,
                                cl::NDRange(kCpuGroupWidth, kCpuGroupHeight));
}

void Renderer::render(int width, int height, Image& out)
{
    if (width != width_ || height != height_)
        allocateFor(width, height);
    if (out.width != width || out.height != height)
        out = Image(width, height);
    const bool in_place = row_pitch_ == unsigned(width);
    if (in_place)
        bindFrame(out);

    enqueueFrame(unsigned(height));
    if (in_place)
        readBound(out);
    else
        readPadded(out);
}

} // namespace rc
