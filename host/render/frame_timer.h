// Median and percentiles of the wall time of repeated work, for --frames and the viewer.
#pragma once

#include <chrono>
#include <vector>

namespace rc {

class FrameTimes {
public:
    void add(std::chrono::steady_clock::duration d) { samples_.push_back(d); }
    double medianMilliseconds() const;
    // The nearest-rank percentile, p in (0, 100]: the smallest sample that at least p% of
    // the samples do not exceed. 0 without samples.
    double percentileMilliseconds(double p) const;
    std::size_t count() const { return samples_.size(); }

private:
    std::vector<std::chrono::steady_clock::duration> samples_;
};

} // namespace rc
