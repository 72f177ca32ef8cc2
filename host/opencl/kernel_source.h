// The kernels' OpenCL C, embedded at build time (cmake/embed_kernels.cmake) so the
// program never depends on the folder it was started from.
#pragma once

#include <string>

namespace rc {

// kernels/raycaster_types.h followed by the .cl files in dependency order.
const std::string& kernelSource();

} // namespace rc
