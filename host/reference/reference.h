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

// A ray o + t d, t > 0. A ray that leaves a sphere's surface (a shadow or reflected ray)
// names it: for that sphere only the root other than t = 0 counts, which is exact.
struct ReferenceRay {
    Vec3 origin;
    Vec3 direction;
    std::optional<std::size_t> leaving;
};

// The two queries every other part asks "what does this ray meet" through.
// Closest hit: the nearest surface with t > 0, ties to the lower sphere index; the
// quadratic of docs/spec.md, "Intersection", with the corrected discriminant, in double.
std::optional<RayHit> referenceClosestHit(const Scene& scene, const ReferenceRay& ray);
// Occluded: whether some sphere's surface lies at a t in the open interval (0, t_max).
bool referenceOccluded(const Scene& scene, const ReferenceRay& ray, double t_max);

// The closest hit of the eye ray e + t d.
std::optional<RayHit> referenceIntersect(const Scene& scene, Vec3 e, Vec3 d);

// The unclamped linear colour of the path along `ray` (docs/spec.md's rho, with shadows and
// mirror reflections where the scene asks), `depth` reflections in (the eye's ray: 0).
Rgb referenceRadiance(const Scene& scene, const ReferenceRay& ray, int depth);

// The unclamped linear colour of pixel (i, j).
Rgb referenceColor(const Scene& scene, int width, int height, int i, int j);

// clamp(rho, 0, 1), then round(255 * value).
std::uint8_t referenceChannelByte(double value);

// The whole image, bottom row first, alpha 255.
Image renderReference(const Scene& scene, int width, int height);

// Pixel (i, j) of renderReference's image into `image` (its size is the frame's).
void writeReferencePixel(const Scene& scene, int i, int j, Image& image);

} // namespace rc
