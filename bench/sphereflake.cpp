// Haines' sphereflake, as SPD's balls.c builds it (Standard Procedural Databases, 1987):
// each sphere has 9 children of a third its radius touching it, 6 around its equator and
// 3 above, its "equator" and "above" taken about the direction from its parent.
#include "bench/scene_generators.h"

#include "bench/scene_parts.h"

#include <array>
#include <cmath>
#include <numbers>

namespace rc::scenes {

namespace {

constexpr int kChildren = 9;
constexpr double kChildScale = 1.0 / 3.0; // balls.c's SCALE_MULTIPLIER
constexpr double kRootRadius = 0.5;
constexpr Vec3 kUp{0.0, 0.0, 1.0}; // SPD scenes are z-up

// balls.c's viewpoint and light positions.
constexpr Vec3 kEye{2.1, 1.3, 1.7};
constexpr Vec3 kLookAt{0.0, 0.0, 0.0};
constexpr double kFieldOfViewDegrees = 45.0;
constexpr Vec3 kDirectionalFrom{4.0, 3.0, 2.0};
constexpr Vec3 kPointLight{1.0, -4.0, 4.0};

constexpr double kGroundRadius = 1e4;
constexpr double kGroundTop = -kRootRadius; // balls.c's floor, under the root sphere

// Rotation of `v` by `angle` about the unit `axis` (Rodrigues; lib_create_axis_rotate_matrix).
Vec3 rotate(Vec3 v, Vec3 axis, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return c * v + s * cross(axis, v) + ((1 - c) * dot(axis, v)) * axis;
}

// The rotation that takes +z to the unit `direction`, applied to `v` (balls.c's choice).
Vec3 alignZ(Vec3 v, Vec3 direction)
{
    if (direction.z >= 1.0)
        return v;
    if (direction.z <= -1.0)
        return {-v.x, v.y, -v.z}; // a half turn about y
    const Vec3 axis = normalize(cross(kUp, direction));
    return rotate(v, axis, std::acos(direction.z));
}

// balls.c's create_objset: a trio of directions tilted up by asin(2/sqrt 6) about
// (1,-1,0), then turned by 0, 120 and 240 degrees about z.
std::array<Vec3, kChildren> childDirections()
{
    const double d = 1.0 / std::sqrt(2.0);
    const std::array<Vec3, 3> trio{Vec3{d, d, 0.0}, Vec3{d, 0.0, -d}, Vec3{0.0, d, -d}};
    const Vec3 tilt_axis = normalize(Vec3{1.0, -1.0, 0.0});
    const double tilt = std::asin(2.0 / std::sqrt(6.0));
    std::array<Vec3, kChildren> out;
    for (int set = 0; set < 3; ++set)
        for (int k = 0; k < 3; ++k)
            out[3 * set + k] =
                rotate(rotate(trio[k], tilt_axis, tilt), kUp, set * 2.0 * std::numbers::pi / 3.0);
    return out;
}

Sphere flakeSphere(Vec3 center, double radius)
{
    Sphere s;
    s.center = center;
    s.radius = radius;
    s.color = {1.0, 0.9, 0.7};
    s.material = {0.1, 0.5, 0.5, 30.0, 1.0};
    return s;
}

// balls.c's output_object: the sphere, then (depth first) its children.
void addFlake(int depth, Vec3 center, double radius, Vec3 direction,
              const std::array<Vec3, kChildren>& directions, std::vector<Sphere>& out)
{
    out.push_back(flakeSphere(center, radius));
    if (depth == 0)
        return;
    const double child_radius = radius * kChildScale;
    const double distance = radius + child_radius;
    for (const Vec3& d : directions) {
        const Vec3 child_direction = alignZ(d, direction);
        addFlake(depth - 1, center + distance * child_direction, child_radius, child_direction,
                 directions, out);
    }
}

Sphere groundSphere()
{
    Sphere g;
    g.center = {0.0, 0.0, kGroundTop - kGroundRadius};
    g.radius = kGroundRadius;
    g.color = {1.0, 0.75, 0.33}; // balls.c's beige floor
    g.material = {0.2, 0.8, 0.0, 1.0, 0.0};
    return g;
}

} // namespace

Scene sphereflake(int level)
{
    Scene scene;
    scene.camera = lookAtCamera(kEye, kLookAt, kUp, kFieldOfViewDegrees, 1.0);
    scene.lights = {AmbientLight{{0.2, 0.2, 0.2}},
                    DirectionalLight{-1.0 * kDirectionalFrom, {0.6, 0.6, 0.6}},
                    PointLight{kPointLight, {0.6, 0.6, 0.6}}};
    addFlake(level, {0.0, 0.0, 0.0}, kRootRadius, kUp, childDirections(), scene.spheres);
    scene.spheres.push_back(groundSphere());
    return scene;
}

} // namespace rc::scenes
