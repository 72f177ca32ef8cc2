#include "host/render/frame_timer.h"

#include <algorithm>
#include <cmath>

namespace rc {

double FrameTimes::medianMilliseconds() const
{
    if (samples_.empty())
        return 0;
    auto sorted = samples_;
    const std::size_t mid = sorted.size() / 2;
    std::nth_element(sorted.begin(), sorted.begin() + mid, sorted.end());
    auto median = sorted[mid];
    if (sorted.size() % 2 == 0) { // mean of the two middle samples
        const auto lower = *std::max_element(sorted.begin(), sorted.begin() + mid);
        median = (median + lower) / 2;
    }
    return std::chrono::duration<double, std::milli>(median).count();
}

double FrameTimes::percentileMilliseconds(double p) const
{
    if (samples_.empty())
        return 0;
    auto sorted = samples_;
    const auto rank = std::size_t(std::ceil(p / 100.0 * double(sorted.size())));
    const std::size_t index = std::clamp<std::size_t>(rank, 1, sorted.size()) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + index, sorted.end());
    return std::chrono::duration<double, std::milli>(sorted[index]).count();
}

} // namespace rc
