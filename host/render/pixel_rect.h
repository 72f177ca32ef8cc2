// A rectangle of a frame's pixels: columns [x0, x1) and rows [y0, y1), row 0 at the bottom
// as the camera counts them. Empty when x0 >= x1 or y0 >= y1.
#pragma once

#include <algorithm>

namespace rc {

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    bool empty() const { return x0 >= x1 || y0 >= y1; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }

    // The smallest rectangle holding both.
    PixelRect merged(const PixelRect& o) const
    {
        if (empty())
            return o;
        if (o.empty())
            return *this;
        return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
    }

    bool operator==(const PixelRect&) const = default;
};

// Every pixel of a width x height frame.
inline PixelRect wholeFrame(int width, int height)
{
    return {0, 0, width, height};
}

} // namespace rc
