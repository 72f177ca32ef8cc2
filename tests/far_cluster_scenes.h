// A traced scene moved far from 0, the camera and the point lights with it: there float's
// spacing is larger than a shadow's or a reflection's detail, and the shadow and reflected
// rays of the extended path start from float-float positions (kernels/ray_queries.cl).
// kernel_trace_test's extended path, and the BVH's, the lists' and the drag's bit-identity
// on it.
#pragma once

#include "host/render/renderer.h"
#include "host/scene/scene.h"
#include "random_scenes.h"

#include <variant>

namespace rc::test {

// Where the scenes are moved to: about 1e5 from 0, in no axis's direction.
inline constexpr Vec3 kFarOffset{49827.3, -24913.6, -83045.5};

// `scene` shrunk by `shrink` about its eye, then moved by kFarOffset.
inline Scene shrunkAndMovedFar(Scene scene, double shrink)
{
    const Vec3 eye = scene.camera.eye;
    const auto place = [&](Vec3 p) { return eye + shrink * (p - eye) + kFarOffset; };
    Camera& c = scene.camera;
    for (Vec3* p : {&c.lower_left, &c.upper_left, &c.lower_right, &c.upper_right})
        *p = place(*p);
    c.eye = place(c.eye);
    for (Sphere& s : scene.spheres) {
        s.center = place(s.center);
        s.radius *= shrink;
    }
    for (Light& light : scene.lights)
        if (auto* p = std::get_if<PointLight>(&light))
            p->position = place(p->position);
    return scene;
}

// A seeded random traced scene of `spheres` spheres to depth `depth`, shrunk 100 times and
// moved far: the BVH's and the lights' lists' bit-identity on the extended path.
inline Scene randomSceneMovedFar(unsigned seed, int depth, int spheres)
{
    constexpr double kShrink = 0.01;
    RandomSceneShape shape;
    shape.spheres = spheres;
    return shrunkAndMovedFar(randomTracedScene(seed, depth, shape), kShrink);
}

// --precision float-float's options: every sphere on the float-float path.
inline RendererOptions floatFloatForEverySphere()
{
    RendererOptions options;
    options.extended = ExtendedPath::FloatFloat;
    options.extended_spheres = ExtendedSpheres::Every;
    return options;
}

} // namespace rc::test
