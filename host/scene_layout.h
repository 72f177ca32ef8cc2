// The scene in the kernels' memory layout (kernels/raycaster_types.h).
#pragma once

#include "host/scene.h"
#include "kernels/raycaster_types.h"

#include <vector>

namespace rc {

struct DeviceScene {
    rc_camera camera{};
    std::vector<rc_sphere> spheres;
    std::vector<rc_light> lights; // directional lights first, then point lights
};

// Precomputes what is the same for every pixel: the viewport's bilinear coefficients,
// the summed ambient light, the unit incidence vector -d/|d| of each directional light.
DeviceScene layOutScene(const Scene& scene);

// Just the eye and viewport part of `out` (the rest, ambient and background, is kept).
void layOutCamera(const Camera& camera, rc_camera& out);

} // namespace rc
