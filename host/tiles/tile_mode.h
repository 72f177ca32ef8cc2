// Whether a frame walks per-tile sphere lists or tests every sphere at every pixel
// (--tiles).
#pragma once

namespace rc {

enum class TileMode {
    Auto,   // the lists where the renderer's cost rule says they pay, else every sphere
    Always, // the lists; a scene whose lists do not fit is refused
    Never,  // every sphere at every pixel
};

} // namespace rc
