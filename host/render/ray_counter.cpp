#include "host/render/ray_counter.h"

#include "kernels/raycaster_types.h"

namespace rc {

RayCounter::RayCounter(const cl::Context& context, bool traced, FrameKernels& kernels)
    : traced_(traced)
{
    cl_uint zeros[RC_RAY_KINDS] = {};
    counts_ = cl::Buffer(context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, sizeof(zeros), zeros);
    kernels.set(kArgRayCounts, counts_);
    kernels.set(kArgCountRays, cl_uint(0));
}

void RayCounter::count(bool on, FrameKernels& kernels)
{
    on_ = traced_ && on;
    kernels.set(kArgCountRays, cl_uint(on_ ? 1 : 0));
}

void RayCounter::startFrame(const cl::CommandQueue& queue, std::uint64_t pixels)
{
    if (!on_)
        return;
    pixels_ = pixels;
    // Zeroed by a write. Workaround (Oclgrind 21.10): it does not take a fill as
    // initialising the buffer.
    static const cl_uint kZeros[RC_RAY_KINDS] = {};
    queue.enqueueWriteBuffer(counts_, CL_FALSE, 0, sizeof(kZeros), kZeros);
    counted_ = true;
}

RayCounts RayCounter::read(const cl::CommandQueue& queue) const
{
    if (!on_ || !counted_)
        return {};
    cl_uint counts[RC_RAY_KINDS] = {};
    queue.enqueueReadBuffer(counts_, CL_TRUE, 0, sizeof(counts), counts);
    return {pixels_, counts[RC_RAY_KIND_SHADOW], counts[RC_RAY_KIND_REFLECTED]};
}

} // namespace rc
