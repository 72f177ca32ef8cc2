// The kernels' OpenCL C, embedded at build time (cmake/embed_kernels.cmake) so the
// program never depends on the folder it was started from.
#pragma once

#include <string>

namespace rc {

// kernels/frame.cl and kernels/tile_frame.cl with their includes resolved, each kernel
// file once, where it is first included (cmake/embed_kernels.cmake).
const std::string& kernelSource();

} // namespace rc
