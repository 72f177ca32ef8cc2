// Frames while the camera moves. A view whose whole frame takes longer than the move budget
// (--move-budget) shows its moving frames at a fraction of the window's width and height,
// stretched over the window, as the viewports of Blender and Cycles do while navigating;
// once the camera rests for kRestSeconds, the exact frame follows. Only moving frames are
// previews: the frame shown at rest, every drag frame and every frame `s` saves are exact.
#pragma once

#include "viewer/frame_size.h"

#include <algorithm>
#include <cmath>

namespace rc {

// The most a preview divides the width and height by: beyond it a preview no longer shows
// where the spheres are.
inline constexpr int kMostPreviewDivisor = 8;
// The camera rests once no move has come for this long.
inline constexpr double kRestSeconds = 0.15;

// The smallest divisor d of the width and height whose frame, estimated as the whole frame's
// time over d^2 (its cost is nearly all per pixel: rays, shading, read-back and upload),
// fits the budget: 1 where the whole frame does or the budget is 0 (previews off), at most
// kMostPreviewDivisor.
inline int previewDivisor(double whole_frame_ms, double budget_ms)
{
    if (budget_ms <= 0 || whole_frame_ms <= budget_ms)
        return 1;
    const int divisor = int(std::ceil(std::sqrt(whole_frame_ms / budget_ms)));
    return std::clamp(divisor, 1, kMostPreviewDivisor);
}

// What the next moving frame divides the size by, from the whole frame's time as last known:
// measured on an exact whole frame, else estimated from a preview as its time times the
// divisor squared, so that a preview slower than the budget makes the next one smaller.
class MovePreview {
public:
    explicit MovePreview(double budget_ms) : budget_ms_(budget_ms) {}

    void wholeFrameTook(double ms) { whole_frame_ms_ = ms; }
    void previewTook(double ms, int divisor) { whole_frame_ms_ = ms * divisor * divisor; }
    int divisor() const { return previewDivisor(whole_frame_ms_, budget_ms_); }

private:
    double budget_ms_;
    double whole_frame_ms_ = 0; // nothing known: exact
};

// The window's size over `divisor`, rounded up, so that the preview covers the window.
inline Size previewSize(Size window, int divisor)
{
    return {(window.width + divisor - 1) / divisor, (window.height + divisor - 1) / divisor};
}

} // namespace rc
