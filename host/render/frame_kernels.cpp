#include "host/render/frame_kernels.h"

#include "kernels/raycaster_types.h"

namespace rc {

FrameKernels::FrameKernels(const cl::Program& program)
    : frame_(program, RC_KERNEL_NAME), tiles_(program, RC_TILE_KERNEL_NAME),
      subset_(program, RC_TILE_SUBSET_KERNEL_NAME)
{
}

} // namespace rc
