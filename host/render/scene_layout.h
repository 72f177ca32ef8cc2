// The scene in the kernels' memory layout (kernels/raycaster_types.h), in float for the
// float kernels and in double for the fp64 one.
#pragma once

#include "host/scene/scene.h"
#include "kernels/raycaster_types.h"

#include <vector>

namespace rc {

template <class Real> struct SceneLayout;

template <> struct SceneLayout<float> {
    using Camera = rc_camera_f32;
    using Sphere = rc_sphere_f32;
    using Light = rc_light_f32;
};

template <> struct SceneLayout<double> {
    using Camera = rc_camera_f64;
    using Sphere = rc_sphere_f64;
    using Light = rc_light_f64;
};

template <class Real> struct DeviceScene {
    typename SceneLayout<Real>::Camera camera{};
    std::vector<typename SceneLayout<Real>::Sphere> spheres;
    std::vector<typename SceneLayout<Real>::Light> lights; // directional first, then point
};

// Precomputes what is the same for every pixel: the viewport's bilinear coefficients,
// the summed ambient light, the unit incidence vector -d/|d| of each directional light.
template <class Real> DeviceScene<Real> layOutScene(const Scene& scene);

// Just the camera block: eye, viewport, ambient, background.
template <class Real> typename SceneLayout<Real>::Camera layOutCamera(const Scene& scene);

} // namespace rc
