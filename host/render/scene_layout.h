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

inline constexpr std::size_t kMirrorReals = RC_MIRROR_REALS;

template <class Real> struct DeviceScene {
    typename SceneLayout<Real>::Camera camera{};
    std::vector<typename SceneLayout<Real>::Sphere> spheres;
    std::vector<typename SceneLayout<Real>::Light> lights; // directional first, then point
    // each sphere's kr and a zero (kMirrorReals each), for a program that traces
    // (kernels/trace.cl); empty otherwise
    std::vector<Real> mirrors;
};

// Precomputes what is the same for every pixel: the viewport's bilinear coefficients,
// the summed ambient light, the unit incidence vector -d/|d| of each directional light.
template <class Real> DeviceScene<Real> layOutScene(const Scene& scene);

// Just the camera block: eye, viewport, ambient, background.
template <class Real> typename SceneLayout<Real>::Camera layOutCamera(const Scene& scene);

// What rounding the float layout dropped (kernels/raycaster_types.h's rc_*_lo): for each
// value the extended path reads, double(value) - double(float(value)) as a float, so that
// the float layout's value plus this one holds the double to about 48 bits.
struct SceneRemainders {
    rc_camera_lo camera{};
    std::vector<rc_sphere_lo> spheres; // with the extended path's marks
    std::vector<rc_light_lo> lights;   // in layOutScene's order; zero for directional lights
};

// `extended[k]` marks sphere k for the extended path (an empty vector marks none).
SceneRemainders layOutRemainders(const Scene& scene, const std::vector<bool>& extended);
rc_camera_lo layOutCameraRemainders(const Scene& scene);

} // namespace rc
