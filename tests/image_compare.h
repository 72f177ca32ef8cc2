// Comparing two RGBA8 frames channel by channel.
#pragma once

#include "host/image/image.h"

#include <cstdlib>
#include <string>
#include <vector>

namespace rc::test {

struct PixelDifference {
    int i = 0, j = 0;
    int max_channel_delta = 0;
};

struct ImageComparison {
    int max_delta = 0;                   // largest |a - b| over every channel, 0..255
    std::vector<PixelDifference> beyond; // pixels whose largest delta exceeds the tolerance
};

inline ImageComparison compareImages(const Image& a, const Image& b, int tolerance)
{
    ImageComparison result;
    for (int j = 0; j < a.height; ++j)
        for (int i = 0; i < a.width; ++i) {
            int delta = 0;
            for (int c = 0; c < kBytesPerPixel; ++c)
                delta = std::max(delta, std::abs(int(a.pixel(i, j)[c]) - int(b.pixel(i, j)[c])));
            result.max_delta = std::max(result.max_delta, delta);
            if (delta > tolerance)
                result.beyond.push_back({i, j, delta});
        }
    return result;
}

inline std::string describe(const PixelDifference& d)
{
    return "(" + std::to_string(d.i) + ", " + std::to_string(d.j) + ") off by " +
           std::to_string(d.max_channel_delta) + "/255";
}

} // namespace rc::test
