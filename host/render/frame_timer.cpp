#include "host/render/frame_timer.h"

#include <algorithm>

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

} // namespace rc
