// A double as the nearest float on one side of it: for bounds on the device that must hold
// what the double holds (boxes, distances), rounded outwards.
#pragma once

#include <cmath>
#include <limits>

namespace rc {

// The largest float <= v.
inline float floatBelow(double v)
{
    float f = float(v);
    if (double(f) > v)
        f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}

// The smallest float >= v.
inline float floatAbove(double v)
{
    float f = float(v);
    if (double(f) < v)
        f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

} // namespace rc
