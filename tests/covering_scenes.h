// `count` spheres one behind another in front of the eye, each covering the whole view:
// every tile lists them all, but the first one ends every walk (the early exit).
#pragma once

#include "host/scene/scene.h"

namespace rc::test {

inline Scene coveringStack(int count)
{
    constexpr double kRadius = 150, kDepth = -200, kStep = -10, kJitter = 0.01;
    Scene scene = as4Scene();
    const Sphere proto = scene.spheres.front();
    scene.spheres.clear();
    for (int k = 0; k < count; ++k) {
        Sphere s = proto;
        s.center = {kJitter * k, 0, kDepth + kStep * k};
        s.radius = kRadius;
        scene.spheres.push_back(s);
    }
    return scene;
}

} // namespace rc::test
