#include "viewer/window_title.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

TEST(WindowTitle, NamesDeviceTimeAndMaterial)
{
    EXPECT_EQ(windowTitle("pthread", 3.214, 1, {1.0, 150.0}),
              "raycaster \u2014 pthread \u2014 3.21 ms \u2014 sphere 1: ksm 1.00 ksp 150");
    EXPECT_EQ(windowTitle("pthread", 3.214, 12, {0.5, 20.5}),
              "raycaster \u2014 pthread \u2014 3.21 ms \u2014 sphere 12: ksm 0.50 ksp 20.5");
}

TEST(WindowTitle, APreviewSaysItsFraction)
{
    EXPECT_EQ(windowTitle("pthread", 12.4, 1, {1.0, 150.0}, 2),
              "raycaster \u2014 pthread \u2014 12.40 ms (preview 1/2) \u2014 sphere 1: ksm 1.00 "
              "ksp 150");
    EXPECT_EQ(windowTitle("pthread", 12.4, 1, {1.0, 150.0}, 1).find("preview"), std::string::npos);
}

TEST(WindowTitle, StartsWithRaycaster)
{
    EXPECT_EQ(startingWindowTitle("gpu").rfind("raycaster", 0), 0u);
    EXPECT_EQ(windowTitle("gpu", 0, 1, {}).rfind("raycaster", 0), 0u);
}

TEST(WindowTitle, KspDecimalsFollowItsSize)
{
    EXPECT_EQ(formatKsp(1000), "1000");
    EXPECT_EQ(formatKsp(319.3), "319");
    EXPECT_EQ(formatKsp(20.54), "20.5");
    EXPECT_EQ(formatKsp(1.234), "1.23");
    EXPECT_EQ(formatKsp(0), "0.00");
}

} // namespace
} // namespace rc
