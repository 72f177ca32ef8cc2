// Small spheres just by a point light over a ground 1e4 away, the AS4 shadows scene's
// materials: from the ground the float ray to the light strays from the true segment by more
// than the spheres' sizes, and the shadow rays test them from the light
// (kernels/ray_queries.cl, occlusion_test). kernel_trace_test's hard case and
// kernel_light_lists_test's far receivers.
#pragma once

#include "bench/raytrace_scenes.h"
#include "host/scene/scene.h"

#include <vector>

namespace rc::test {

// A small sphere by the light: where from it, and how large.
struct ByTheLight {
    Vec3 offset;
    double radius;
};

inline Scene byALightOverAFarGround(const std::vector<ByTheLight>& small_spheres)
{
    constexpr double kGroundRadius = 1e5, kGroundDistance = 1e4;
    const Vec3 light{0, 0, -5};
    Scene scene = scenes::as4Shadows();
    const Light ambient = scene.lights.front();
    const Sphere small = scene.spheres[2], ground = scene.spheres[1];
    scene.spheres.clear();
    for (const ByTheLight& b : small_spheres) {
        Sphere s = small;
        s.center = light + b.offset;
        s.radius = b.radius;
        scene.spheres.push_back(s);
    }
    Sphere far_ground = ground;
    far_ground.center = {0, 0, -kGroundDistance - kGroundRadius};
    far_ground.radius = kGroundRadius;
    scene.spheres.push_back(far_ground);
    scene.lights = {ambient, PointLight{light, {1, 1, 1}, true}};
    return scene;
}

} // namespace rc::test
