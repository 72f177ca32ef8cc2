// The oracle: the assignment's formulas in plain double-precision C++, one pixel at a
// time, written apart from the kernels (it shares none of their maths) so that a bug
// in one is not a bug in both. Clarity over speed.
#pragma once

#include "host/image/image.h"
#include "host/scene/scene.h"

#include <optional>

namespace rc {

struct RayHit {
    double t = 0;
    std::size_t sphere = 0;
};

// Pixel (i, j) of a width x height image, j = 0 the bottom row, sampled at its centre.
Vec3 referenceViewportPoint(const Camera& camera, int width, int height, int i, int j);

// The nearest hit with t > 0 of e + t d; the quadratic of spec-notes with the
// corrected discriminant, in double.
std::optional<RayHit> referenceIntersect(const Scene& scene, Vec3 e, Vec3 d);

// The unclamped linear colour of pixel (i, j).
Rgb referenceColor(const Scene& scene, int width, int height, int i, int j);

// clamp(rho, 0, 1), then round(255 * value).
std::uint8_t referenceChannelByte(double value);

// The whole image, bottom row first, alpha 255.
Image renderReference(const Scene& scene, int width, int height);

// Pixel (i, j) of renderReference's image into `image` (its size is the frame's).
void writeReferencePixel(const Scene& scene, int i, int j, Image& image);

} // namespace rc
