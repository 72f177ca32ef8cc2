#include "bench/scene_parts.h"

#include <cmath>
#include <numbers>

namespace rc::scenes {

Camera as4Camera()
{
    return as4Scene().camera;
}

Camera lookAtCamera(Vec3 eye, Vec3 at, Vec3 up, double vertical_fov_degrees, double aspect)
{
    const Vec3 forward = normalize(at - eye);
    const Vec3 right = normalize(cross(forward, up));
    const Vec3 true_up = cross(right, forward);
    const double half_height = std::tan(vertical_fov_degrees * std::numbers::pi / 360.0);
    const Vec3 centre = eye + forward;
    const Vec3 dx = (half_height * aspect) * right;
    const Vec3 dy = half_height * true_up;
    return Camera{eye, centre - dx - dy, centre - dx + dy, centre + dx - dy, centre + dx + dy};
}

std::vector<Light> as4Lights(Vec3 point_position)
{
    const Scene as4 = as4Scene();
    std::vector<Light> lights;
    for (const auto& a : lightsOf<AmbientLight>(as4))
        lights.push_back(a);
    for (const auto& d : lightsOf<DirectionalLight>(as4))
        lights.push_back(d);
    for (const auto& p : lightsOf<PointLight>(as4))
        lights.push_back(PointLight{point_position, p.color});
    return lights;
}

Sphere paletteSphere(std::size_t index, Vec3 center, double radius)
{
    static const Scene as4 = as4Scene();
    Sphere s = as4.spheres[index % as4.spheres.size()];
    s.center = center;
    s.radius = radius;
    return s;
}

} // namespace rc::scenes
