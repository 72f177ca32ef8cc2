// `s`: the frame on screen, at render resolution, as the next free raycaster-NNNN.bmp.
#pragma once

#include "host/image/image.h"

#include <iosfwd>

namespace rc {

// Writes the BMP into the current folder (never overwriting, atomically) and prints its path
// on `out`. A failed write is reported on `log` and the viewer goes on; returns whether it
// saved.
bool saveFrame(const Image& image, std::ostream& out, std::ostream& log);

} // namespace rc
