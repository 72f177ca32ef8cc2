// The largest image side the program accepts, from --width/--height or a scene file's
// "image". A header of its own so the scene loader (and its fuzzer) need not include the
// command line's OpenCL-dependent headers.
#pragma once

namespace rc {

inline constexpr int kMaxImageSide = 16384;

} // namespace rc
