// A benchmark's image size, and its name in benchmark names ("1920x1080").
#pragma once

#include <string>

namespace rc::bench {

struct FrameSize {
    int width, height;
    std::string name() const { return std::to_string(width) + "x" + std::to_string(height); }
};

} // namespace rc::bench
