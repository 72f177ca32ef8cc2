// A frame's or a window's size in pixels.
#pragma once

namespace rc {

struct Size {
    int width = 0;
    int height = 0;

    bool operator==(const Size&) const = default;
    bool empty() const { return width <= 0 || height <= 0; }
};

} // namespace rc
