#include "viewer/drag_mapping.h"

#include <algorithm>
#include <cmath>

namespace rc {

namespace {

double draggedKsm(double start, double dx, int window_width)
{
    if (dx == 0)
        return start;
    return std::clamp(start + kKsmPerWindowWidth * dx / window_width, kKsmMin, kKsmMax);
}

double draggedKsp(double start, double dy, int window_height)
{
    if (dy == 0)
        return start;
    // A start below kKspMin (even 0, which has no logarithm) drags from kKspMin.
    const double base = std::max(start, kKspMin);
    const double decades = -kKspDecadesPerWindowHeight * dy / window_height;
    const double low = std::min(kKspMin, start);
    const double high = std::max(kKspMax, start);
    return std::clamp(base * std::pow(10.0, decades), low, high);
}

} // namespace

MaterialValues draggedMaterial(MaterialValues at_press, double dx, double dy, int window_width,
                               int window_height)
{
    if (window_width <= 0 || window_height <= 0)
        return at_press;
    return {draggedKsm(at_press.ksm, dx, window_width),
            draggedKsp(at_press.ksp, dy, window_height)};
}

void MaterialDrag::press(double x, double y)
{
    at_press_ = values_;
    press_x_ = x;
    press_y_ = y;
    dragging_ = true;
}

bool MaterialDrag::moveTo(double x, double y, int window_width, int window_height)
{
    if (!dragging_)
        return false;
    const MaterialValues next =
        draggedMaterial(at_press_, x - press_x_, y - press_y_, window_width, window_height);
    const bool changed = next != values_;
    values_ = next;
    return changed;
}

} // namespace rc
