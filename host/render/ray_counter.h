// The rays a tracing program's frames cast, by kind: shadow and reflected rays counted on
// the device where asked (kernels/trace.cl; an atomic per work-item and kind, so only on
// request), eye rays one per pixel.
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/frame_kernels.h"

#include <cstdint>

namespace rc {

// The rays of a tracing program's last frame, by kind (all zero for a program that does
// not trace: it casts eye rays only, one per pixel).
struct RayCounts {
    std::uint64_t eye = 0, shadow = 0, reflected = 0;
};

class RayCounter {
public:
    RayCounter(const cl::Context& context, bool traced, FrameKernels& kernels);

    void count(bool on, FrameKernels& kernels); // for the frames that follow
    // Before each frame of `pixels` pixels: zeroes the counts where they are counted.
    void startFrame(const cl::CommandQueue& queue, std::uint64_t pixels);
    // The last frame's counts, once it is done; zeros where nothing counted.
    RayCounts read(const cl::CommandQueue& queue) const;

private:
    bool traced_;
    bool on_ = false;
    bool counted_ = false;     // some frame counted
    std::uint64_t pixels_ = 0; // the last frame's, each an eye ray
    cl::Buffer counts_;        // RC_RAY_KINDS
};

} // namespace rc
