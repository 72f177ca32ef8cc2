// Median wall time of repeated work, for --frames and the viewer's title.
#pragma once

#include <chrono>
#include <vector>

namespace rc {

class FrameTimes {
public:
    void add(std::chrono::steady_clock::duration d) { samples_.push_back(d); }
    double medianMilliseconds() const;
    std::size_t count() const { return samples_.size(); }

private:
    std::vector<std::chrono::steady_clock::duration> samples_;
};

} // namespace rc
