#include "viewer/drag_mapping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rc {
namespace {

constexpr int kWidth = 512;
constexpr int kHeight = 512;
constexpr MaterialValues kDefault{1.0, 150.0}; // the AS4 scene's sphere 1

TEST(DraggedMaterial, NoMovementChangesNothing)
{
    EXPECT_EQ(draggedMaterial(kDefault, 0, 0, kWidth, kHeight), kDefault);
    // Even a start outside the drag's ksp range stays as it is.
    const MaterialValues odd{0.3, 1e4};
    EXPECT_EQ(draggedMaterial(odd, 0, 0, kWidth, kHeight), odd);
}

TEST(DraggedMaterial, WholeWidthSpansKsmRange)
{
    const MaterialValues start{0.0, 150.0};
    EXPECT_DOUBLE_EQ(draggedMaterial(start, kWidth, 0, kWidth, kHeight).ksm, 1.0);
    EXPECT_DOUBLE_EQ(draggedMaterial(start, kWidth / 4.0, 0, kWidth, kHeight).ksm, 0.25);
    EXPECT_DOUBLE_EQ(draggedMaterial(kDefault, -kWidth / 2.0, 0, kWidth, kHeight).ksm, 0.5);
}

TEST(DraggedMaterial, KsmIsClamped)
{
    EXPECT_EQ(draggedMaterial(kDefault, 100, 0, kWidth, kHeight).ksm, kKsmMax);
    EXPECT_EQ(draggedMaterial(kDefault, -3.0 * kWidth, 0, kWidth, kHeight).ksm, kKsmMin);
}

TEST(DraggedMaterial, HorizontalDragKeepsKspExactly)
{
    EXPECT_EQ(draggedMaterial(kDefault, -37, 0, kWidth, kHeight).ksp, kDefault.ksp);
}

TEST(DraggedMaterial, UpwardDragRaisesKspLogarithmically)
{
    const MaterialValues start{0.5, 1.0};
    // Screen y grows downwards: dy < 0 is up. A whole height is three decades.
    EXPECT_NEAR(draggedMaterial(start, 0, -kHeight, kWidth, kHeight).ksp, 1000.0, 1e-9);
    EXPECT_NEAR(draggedMaterial(start, 0, -kHeight / 3.0, kWidth, kHeight).ksp, 10.0, 1e-12);
    const MaterialValues high{0.5, 100.0};
    EXPECT_NEAR(draggedMaterial(high, 0, kHeight / 3.0, kWidth, kHeight).ksp, 10.0, 1e-12);
    EXPECT_EQ(draggedMaterial(high, 0, kHeight / 3.0, kWidth, kHeight).ksm, high.ksm);
}

TEST(DraggedMaterial, KspIsClamped)
{
    EXPECT_EQ(draggedMaterial(kDefault, 0, -kHeight, kWidth, kHeight).ksp, kKspMax);
    EXPECT_EQ(draggedMaterial(kDefault, 0, kHeight, kWidth, kHeight).ksp, kKspMin);
}

TEST(DraggedMaterial, KspOutsideTheRangeIsReachableAgain)
{
    // A --ksp 0 start drags from kKspMin upwards and can come back down towards 0.
    const MaterialValues zero{0.5, 0.0};
    const double up = draggedMaterial(zero, 0, -kHeight / 3.0, kWidth, kHeight).ksp;
    EXPECT_NEAR(up, 10.0, 1e-12);
    EXPECT_GE(draggedMaterial(zero, 0, kHeight, kWidth, kHeight).ksp, 0.0);
    // A --ksp 1e4 start is not cut to kKspMax by the first small move.
    const MaterialValues big{0.5, 1e4};
    EXPECT_GT(draggedMaterial(big, 0, 1, kWidth, kHeight).ksp, kKspMax);
}

TEST(DraggedMaterial, ScalesWithTheWindow)
{
    EXPECT_DOUBLE_EQ(draggedMaterial({0.0, 1.0}, 100, 0, 200, 100).ksm, 0.5);
    EXPECT_NEAR(draggedMaterial({0.0, 1.0}, 0, -100, 200, 100).ksp, 1000.0, 1e-9);
}

TEST(DraggedMaterial, EmptyWindowChangesNothing)
{
    EXPECT_EQ(draggedMaterial(kDefault, 10, 10, 0, kHeight), kDefault);
    EXPECT_EQ(draggedMaterial(kDefault, 10, 10, kWidth, 0), kDefault);
}

TEST(MaterialDrag, MovesOnlyWhilePressed)
{
    MaterialDrag drag(kDefault);
    EXPECT_FALSE(drag.moveTo(0, 0, kWidth, kHeight));
    EXPECT_EQ(drag.values(), kDefault);
    EXPECT_FALSE(drag.dragging());
}

TEST(MaterialDrag, ClickWithoutMovementChangesNothing)
{
    MaterialDrag drag(kDefault);
    drag.press(100, 100);
    EXPECT_FALSE(drag.moveTo(100, 100, kWidth, kHeight));
    drag.release();
    EXPECT_EQ(drag.values(), kDefault);
}

TEST(MaterialDrag, IsRelativeToThePressAndPersists)
{
    MaterialDrag drag(kDefault);
    drag.press(300, 300);
    EXPECT_TRUE(drag.moveTo(300 - kWidth / 4.0, 300, kWidth, kHeight));
    EXPECT_DOUBLE_EQ(drag.values().ksm, 0.75);
    drag.release();
    EXPECT_FALSE(drag.moveTo(0, 0, kWidth, kHeight)); // released: the cursor is free
    EXPECT_DOUBLE_EQ(drag.values().ksm, 0.75);

    drag.press(10, 10); // a second drag starts from 0.75, wherever the cursor is
    EXPECT_TRUE(drag.moveTo(10 - kWidth / 4.0, 10, kWidth, kHeight));
    EXPECT_DOUBLE_EQ(drag.values().ksm, 0.5);
    EXPECT_EQ(drag.values().ksp, kDefault.ksp);
}

TEST(MaterialDrag, BackToThePressRestoresTheStart)
{
    MaterialDrag drag(kDefault);
    drag.press(256, 256);
    EXPECT_TRUE(drag.moveTo(100, 200, kWidth, kHeight));
    EXPECT_TRUE(drag.moveTo(256, 256, kWidth, kHeight));
    EXPECT_EQ(drag.values(), kDefault);
}

TEST(MaterialDrag, ReportsChangeOnlyWhenValuesChange)
{
    MaterialDrag drag(kDefault);
    drag.press(256, 256);
    // ksm is already at its maximum: moving right, level, changes nothing.
    EXPECT_FALSE(drag.moveTo(400, 256, kWidth, kHeight));
    EXPECT_TRUE(drag.moveTo(400, 250, kWidth, kHeight));
}

} // namespace
} // namespace rc
