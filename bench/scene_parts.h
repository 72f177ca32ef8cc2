// Pieces the scene generators share: the AS4 camera and lights, a look-at camera, and a
// palette of the AS4 scene's three materials.
#pragma once

#include "host/scene/scene.h"

#include <cstddef>

namespace rc::scenes {

// Eye at the origin, viewport z = -3 spanning -1..1 in x and y (docs/spec.md).
Camera as4Camera();

// A camera at `eye` looking at `at`, `up` roughly up, whose viewport lies at distance 1 and
// spans `vertical_fov_degrees` vertically and `aspect` times as much horizontally.
Camera lookAtCamera(Vec3 eye, Vec3 at, Vec3 up, double vertical_fov_degrees, double aspect);

// The AS4 scene's ambient and directional lights and its point light's colour, with the
// point light at `point_position` (each scene puts it where no sphere contains it).
std::vector<Light> as4Lights(Vec3 point_position);

// Sphere `index` of a generated scene takes the AS4 scene's sphere (index mod 3): its
// colour and material, so a field shows metal, plastic and chalk side by side.
Sphere paletteSphere(std::size_t index, Vec3 center, double radius);

} // namespace rc::scenes
