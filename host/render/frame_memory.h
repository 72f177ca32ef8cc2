// Where the frame kernels write a frame, and how it comes back into an Image: the image's
// own memory where the device's rows are its rows (no copy on a CPU device), else a device
// buffer whose rows are padded to a whole number of work-items.
#pragma once

#include "host/image/image.h"
#include "host/opencl/opencl.h"
#include "host/render/frame_kernels.h"
#include "host/render/pixel_rect.h"

#include <cstdint>

namespace rc {

class FrameMemory {
public:
    FrameMemory(const cl::Context& context, const cl::Device& device, unsigned lanes);

    // Room for a width x height frame, bound to the kernels where it is the device's own;
    // throws RuntimeFailure where the device cannot allocate it.
    void allocate(int width, int height, FrameKernels& kernels);
    // Before a frame into `out` (already width x height): binds its memory where it can.
    void bind(Image& out, FrameKernels& kernels);
    // After it: the whole frame, or the pixels of `rect`, into `out`; waits for the queue.
    void read(const cl::CommandQueue& queue, Image& out);
    void read(const cl::CommandQueue& queue, Image& out, const PixelRect& rect);

    int width() const { return width_; }
    int height() const { return height_; }
    unsigned rowPitch() const { return row_pitch_; } // pixels per row on the device
    bool inPlace() const { return row_pitch_ == unsigned(width_); }

private:
    cl::Context context_;
    cl::Device device_;
    unsigned lanes_;
    cl::Buffer pixels_; // the device's own, or a CL_MEM_USE_HOST_PTR over bound_frame_
    const std::uint8_t* bound_frame_ = nullptr;
    int width_ = 0, height_ = 0;
    unsigned row_pitch_ = 0; // a multiple of the lanes
};

} // namespace rc
