#include "viewer/move_preview.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

TEST(MovePreview, AFrameWithinTheBudgetIsExact)
{
    EXPECT_EQ(previewDivisor(39.9, 40), 1);
    EXPECT_EQ(previewDivisor(40, 40), 1);
    EXPECT_EQ(previewDivisor(0, 40), 1); // nothing measured yet
}

TEST(MovePreview, ABudgetOfZeroTurnsPreviewsOff)
{
    EXPECT_EQ(previewDivisor(1e6, 0), 1);
}

TEST(MovePreview, TheDivisorIsTheSmallestWhoseSquareFitsTheTime)
{
    EXPECT_EQ(previewDivisor(40.1, 40), 2);
    EXPECT_EQ(previewDivisor(160, 40), 2); // a quarter of the pixels: 40 ms
    EXPECT_EQ(previewDivisor(160.1, 40), 3);
    EXPECT_EQ(previewDivisor(1000, 40), 5);
}

TEST(MovePreview, TheDivisorStopsAtItsMost)
{
    EXPECT_EQ(previewDivisor(1e9, 40), kMostPreviewDivisor);
    EXPECT_EQ(previewDivisor(1, 1e-9), kMostPreviewDivisor);
}

TEST(MovePreview, APreviewCoversTheWindow)
{
    EXPECT_EQ(previewSize({960, 540}, 2), (Size{480, 270}));
    EXPECT_EQ(previewSize({961, 541}, 2), (Size{481, 271}));
    EXPECT_EQ(previewSize({1, 1}, 8), (Size{1, 1}));
    EXPECT_EQ(previewSize({640, 480}, 1), (Size{640, 480}));
}

} // namespace
} // namespace rc
