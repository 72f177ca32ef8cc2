// Medians and nearest-rank percentiles of frame times.
#include "host/render/frame_timer.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

FrameTimes millisecondsOf(std::initializer_list<int> ms)
{
    FrameTimes t;
    for (int m : ms)
        t.add(std::chrono::milliseconds(m));
    return t;
}

TEST(FrameTimes, MedianAndPercentiles)
{
    const FrameTimes t = millisecondsOf({9, 1, 5, 3, 7}); // sorted: 1 3 5 7 9
    EXPECT_DOUBLE_EQ(t.medianMilliseconds(), 5);
    EXPECT_DOUBLE_EQ(t.percentileMilliseconds(99), 9);
    EXPECT_DOUBLE_EQ(t.percentileMilliseconds(40), 3); // rank ceil(2.0) = 2
    EXPECT_DOUBLE_EQ(t.percentileMilliseconds(41), 5); // rank ceil(2.05) = 3
    EXPECT_DOUBLE_EQ(t.percentileMilliseconds(100), 9);
    EXPECT_DOUBLE_EQ(millisecondsOf({4, 2}).medianMilliseconds(), 3);
}

TEST(FrameTimes, HundredSamplesTailIsTheSecondLargest)
{
    FrameTimes t;
    for (int m = 1; m <= 100; ++m)
        t.add(std::chrono::milliseconds(m));
    EXPECT_DOUBLE_EQ(t.percentileMilliseconds(99), 99);
    EXPECT_DOUBLE_EQ(FrameTimes{}.percentileMilliseconds(99), 0);
}

} // namespace
} // namespace rc
