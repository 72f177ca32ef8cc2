// Seeded random scenes of many spheres for the tile-list tests: random cameras (eyes
// anywhere, viewports that are not parallelograms), spheres of radii over four orders of
// magnitude, some around the eye, some behind it, overlapping ones. The seed is the only
// input, so a failure names its scene.
#pragma once

#include "host/scene/scene.h"

#include <random>

namespace rc::test {

struct RandomSceneShape {
    int spheres = 200;
    bool bilinear_viewport = true; // move one corner off the parallelogram
    bool eye_inside_one = false;   // put the eye inside a sphere
};

inline Vec3 randomVec(std::mt19937& rng, double scale)
{
    std::uniform_real_distribution<double> centred(-1, 1);
    return {scale * centred(rng), scale * centred(rng), scale * centred(rng)};
}

// A camera looking roughly down -z from a random eye, with a random skew and, if asked,
// one corner pulled off the plane of the others.
inline Camera randomCamera(std::mt19937& rng, bool bilinear)
{
    std::uniform_real_distribution<double> unit(0, 1);
    Camera c;
    c.eye = randomVec(rng, 2);
    const Vec3 centre = c.eye + Vec3{0.5 * (unit(rng) - 0.5), 0.5 * (unit(rng) - 0.5), -3};
    const Vec3 right{1 + unit(rng), 0.3 * (unit(rng) - 0.5), 0};
    const Vec3 up{0.3 * (unit(rng) - 0.5), 1 + unit(rng), 0.2 * (unit(rng) - 0.5)};
    c.lower_left = centre - right - up;
    c.lower_right = centre + right - up;
    c.upper_left = centre - right + up;
    c.upper_right = centre + right + up;
    if (bilinear)
        c.upper_right = c.upper_right + Vec3{0.6 * unit(rng), -0.4 * unit(rng), 1.5 * unit(rng)};
    return c;
}

inline Sphere randomSphere(std::mt19937& rng, Vec3 eye)
{
    std::uniform_real_distribution<double> unit(0, 1);
    Sphere s;
    s.center = eye + Vec3{12 * (unit(rng) - 0.5), 12 * (unit(rng) - 0.5), 4 - 24 * unit(rng)};
    s.radius = std::pow(10.0, -2 + 2.5 * unit(rng)); // 0.01 .. 3
    s.color = {unit(rng), unit(rng), unit(rng)};
    s.material = {0.4 * unit(rng), unit(rng), unit(rng), 100 * unit(rng), unit(rng)};
    return s;
}

inline Scene randomManySphereScene(unsigned seed, RandomSceneShape shape = {})
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    Scene s = as4Scene();
    s.camera = randomCamera(rng, shape.bilinear_viewport);
    s.background = {0.1 + 0.2 * unit(rng), 0.2 * unit(rng), 0.3 * unit(rng)};
    s.spheres.clear();
    for (int k = 0; k < shape.spheres; ++k)
        s.spheres.push_back(randomSphere(rng, s.camera.eye));
    if (shape.eye_inside_one) {
        Sphere around = randomSphere(rng, s.camera.eye);
        around.center = s.camera.eye + randomVec(rng, 1);
        around.radius = 2 + 20 * unit(rng);
        s.spheres.insert(s.spheres.begin() + int(unit(rng) * s.spheres.size()), around);
    }
    return s;
}

// Seeded scenes (of 40 spheres unless `shape` says), mirrors on about half and shadows
// from both lights.
inline Scene randomTracedScene(unsigned seed, int depth, RandomSceneShape shape = {40})
{
    Scene s = randomManySphereScene(seed, shape);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    for (Sphere& sphere : s.spheres)
        if (unit(rng) < 0.5)
            sphere.material.kr = {unit(rng), unit(rng), unit(rng)};
    for (Light& light : s.lights) {
        if (auto* d = std::get_if<DirectionalLight>(&light))
            d->shadows = true;
        if (auto* p = std::get_if<PointLight>(&light))
            p->shadows = true;
    }
    s.max_depth = depth;
    return s;
}

} // namespace rc::test
