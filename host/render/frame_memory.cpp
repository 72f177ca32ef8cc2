#include "host/render/frame_memory.h"

#include "host/errors.h"
#include "host/render/round_up.h"

#include <array>
#include <cstring>
#include <string>

namespace rc {

FrameMemory::FrameMemory(const cl::Context& context, const cl::Device& device, unsigned lanes)
    : context_(context), device_(device), lanes_(lanes)
{
}

void FrameMemory::allocate(int width, int height, FrameKernels& kernels)
{
    const unsigned pitch = roundUp(unsigned(width), lanes_);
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
    // Rows padded to the lanes cannot be the frame's own: render into the device's memory,
    // read and written (a drag's reshading keeps the pixels where the edited sphere is not
    // nearest).
    pixels_ = inPlace() ? cl::Buffer() : cl::Buffer(context_, CL_MEM_READ_WRITE, bytes);
    kernels.set(kArgWidth, cl_uint(width));
    kernels.set(kArgHeight, cl_uint(height));
    kernels.set(kArgRowPitch, cl_uint(row_pitch_));
    if (pixels_())
        kernels.set(kArgPixels, pixels_);
}

// Where the device's rows are the frame's rows, the kernel writes into the frame's own
// memory through a CL_MEM_USE_HOST_PTR buffer, and reading back is a map: no copy on a
// CPU device (the frame is page-aligned for that), the same transfer as a read on a GPU.
void FrameMemory::bind(Image& out, FrameKernels& kernels)
{
    if (!inPlace() || bound_frame_ == out.rgba.data())
        return;
    pixels_ = cl::Buffer(context_, CL_MEM_READ_WRITE | CL_MEM_USE_HOST_PTR, out.rgba.size(),
                         out.rgba.data());
    kernels.set(kArgPixels, pixels_);
    bound_frame_ = out.rgba.data();
}

void FrameMemory::read(const cl::CommandQueue& queue, Image& out)
{
    if (!inPlace()) {
        read(queue, out, {0, 0, out.width, out.height});
        return;
    }
    const std::size_t bytes = out.rgba.size();
    void* mapped = queue.enqueueMapBuffer(pixels_, CL_TRUE, CL_MAP_READ, 0, bytes);
    if (mapped != out.rgba.data()) // allowed by the specification, not seen on PoCL
        std::memcpy(out.rgba.data(), mapped, bytes);
    queue.enqueueUnmapMemObject(pixels_, mapped);
    queue.finish();
}

// The rows [y0, y1), columns [x0, x1) of the frame into `out`: where the frame is bound,
// the whole of it (a map costs the same); nothing to copy where `rect` is empty.
void FrameMemory::read(const cl::CommandQueue& queue, Image& out, const PixelRect& rect)
{
    if (inPlace()) {
        read(queue, out);
        return;
    }
    if (rect.empty()) {
        queue.finish();
        return;
    }
    const std::size_t row_bytes = std::size_t(out.width) * kBytesPerPixel;
    const std::array<cl::size_type, 3> origin{std::size_t(rect.x0) * kBytesPerPixel,
                                              cl::size_type(rect.y0), 0};
    const std::array<cl::size_type, 3> region{std::size_t(rect.width()) * kBytesPerPixel,
                                              cl::size_type(rect.height()), 1};
    queue.enqueueReadBufferRect(pixels_, CL_TRUE, origin, origin, region,
                                std::size_t(row_pitch_) * kBytesPerPixel, 0, row_bytes, 0,
                                out.rgba.data());
}

} // namespace rc
