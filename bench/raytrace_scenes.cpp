#include "bench/raytrace_scenes.h"

#include "bench/scene_generators.h"

namespace rc::scenes {

namespace {

constexpr double kAs4MirrorReflectance = 0.5;
constexpr double kHallReflectance = 0.9;
constexpr int kAs4MirrorDepth = 5;

void castShadows(Scene& scene)
{
    for (Light& light : scene.lights) {
        if (auto* d = std::get_if<DirectionalLight>(&light))
            d->shadows = true;
        if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = true;
    }
}

} // namespace

Scene as4Shadows()
{
    Scene s = as4Scene();
    castShadows(s);
    return s;
}

Scene as4Mirrors()
{
    Scene s = as4Shadows();
    for (Sphere& sphere : s.spheres)
        sphere.material.kr = {kAs4MirrorReflectance, kAs4MirrorReflectance, kAs4MirrorReflectance};
    s.max_depth = kAs4MirrorDepth;
    return s;
}

Scene hallOfMirrors()
{
    Scene s = as4Shadows();
    // sphere 1 (the edited one) on the left, its twin on the right, a gap of 0.4 between;
    // a small matte sphere between them, in front, for the mirrors to repeat
    const Material mirror{0.1,  0.2, 0.6,
                          60.0, 0.5, {kHallReflectance, kHallReflectance, kHallReflectance}};
    s.spheres = {
        {{-3.2, 0.0, -14.0}, 3.0, {0.4, 0.5, 0.9}, mirror},
        {{3.2, 0.0, -14.0}, 3.0, {0.9, 0.4, 0.5}, mirror},
        {{0.0, -0.6, -9.0}, 0.5, {0.5, 0.9, 0.4}, {0.5, 0.5, 0.3, 4.0, 0.5}},
    };
    s.background = {0.05, 0.05, 0.1};
    s.max_depth = kMostMaxDepth;
    return s;
}

Scene tracedClutter(int count, unsigned seed, double kr)
{
    Scene s = clutter(count, seed);
    castShadows(s);
    for (std::size_t k = 0; k + 1 < s.spheres.size(); ++k) // the last is the ground
        s.spheres[k].material.kr = {kr, kr, kr};
    s.max_depth = kAs4MirrorDepth;
    return s;
}

Scene whittedSphereflake(int level)
{
    constexpr double kFlakeReflectance = 0.5;
    const Rgb each_light{0.4, 0.4, 0.4};
    Scene s = sphereflake(level);
    s.lights = {AmbientLight{{0.2, 0.2, 0.2}}, PointLight{{4, 3, 2}, each_light, true},
                PointLight{{1, -4, 4}, each_light, true}, PointLight{{-3, 1, 5}, each_light, true}};
    for (std::size_t k = 0; k + 1 < s.spheres.size(); ++k) // the last is the ground
        s.spheres[k].material.kr = {kFlakeReflectance, kFlakeReflectance, kFlakeReflectance};
    s.max_depth = kAs4MirrorDepth;
    return s;
}

Scene shadowedField(int count, bool directional_too)
{
    Scene s = sphereField(count);
    for (Light& light : s.lights) {
        if (auto* d = std::get_if<DirectionalLight>(&light))
            d->shadows = directional_too;
        if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = true;
    }
    return s;
}

Scene withoutTracing(Scene scene)
{
    for (Light& light : scene.lights) {
        if (auto* d = std::get_if<DirectionalLight>(&light))
            d->shadows = false;
        if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = false;
    }
    for (Sphere& sphere : scene.spheres)
        sphere.material.kr = {0, 0, 0};
    return scene;
}

} // namespace rc::scenes
