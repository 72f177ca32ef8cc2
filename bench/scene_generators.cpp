#include "bench/scene_generators.h"

#include "bench/scene_parts.h"
#include "bench/seeded_random.h"

#include <algorithm>
#include <cmath>

namespace rc::scenes {

namespace {

// The AS4 viewport lies at z = -3 and spans -1..1: at depth d the view spans -d/3..d/3.
constexpr double kViewportDistance = 3.0;

// ---- field ----
constexpr double kFieldDepth = 20.0;
constexpr double kFieldFill = 0.95; // sphere diameter / grid cell: nearly touching

// ---- depth stack ----
constexpr double kStackFirstZ = -10.0;
constexpr double kStackSpacing = 1.5;
constexpr double kStackRadius = 0.5;
constexpr double kStackJitter = 0.05; // largest offset across the axis
constexpr unsigned kStackSeed = 8;    // the stack is one fixed scene per count
constexpr Vec3 kStackPointLight{2.0, 2.0, -6.0};

// ---- clutter ----
constexpr double kClutterMinRadius = 1e-3;
constexpr double kClutterMaxRadius = 3.0;
constexpr double kClutterNearDepth = 2.0, kClutterFarDepth = 40.0;
constexpr double kClutterViewMargin = 1.2; // positions spread a little beyond the view
constexpr double kBehindShare = 0.1;       // spheres placed behind the eye
constexpr double kBehindNear = 0.5, kBehindFar = 15.0, kBehindSpread = 8.0;
constexpr double kOverlapShare = 0.1; // spheres placed overlapping the one before
constexpr double kClearance = 1.01;   // a sphere keeps this much of its radius off sight lines
constexpr Vec3 kClutterFirstCenter{0.0, 0.0, -6.0};
constexpr double kClutterFirstRadius = 1.0;
constexpr Vec3 kClutterPointLight{0.0, 5.0, -10.0};
constexpr double kGroundRadius = 1e4;
constexpr double kGroundTop = -3.0; // y of the ground's top, under the eye
constexpr double kGroundZ = -20.0;

double halfView(double depth)
{
    return depth / kViewportDistance;
}

// Distance from `p` to the segment from `a` to `b`.
double distanceToSegment(Vec3 p, Vec3 a, Vec3 b)
{
    const Vec3 ab = b - a;
    const double s = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    return length(p - (a + s * ab));
}

Sphere groundSphere()
{
    Sphere g;
    g.center = {0.0, kGroundTop - kGroundRadius, kGroundZ};
    g.radius = kGroundRadius;
    g.color = {0.6, 0.6, 0.6};
    g.material = {0.2, 0.7, 0.1, 10.0, 0.0};
    return g;
}

Vec3 clutterCenter(SeededRandom& random, const std::vector<Sphere>& placed)
{
    if (placed.size() > 1 && random.uniform() < kOverlapShare) {
        const Sphere& before = placed.back();
        return before.center + (before.radius * random.uniform()) * random.unitVector();
    }
    if (random.uniform() < kBehindShare)
        return {random.uniform(-kBehindSpread, kBehindSpread),
                random.uniform(-kBehindSpread, kBehindSpread),
                random.uniform(kBehindNear, kBehindFar)};
    const double depth = random.uniform(kClutterNearDepth, kClutterFarDepth);
    const double spread = kClutterViewMargin * halfView(depth);
    return {random.uniform(-spread, spread), random.uniform(-spread, spread), -depth};
}

// Neither hides spheres[0]'s centre from the eye (so it cannot contain the eye) nor holds
// the point light.
bool clutterAllowed(const Sphere& s, Vec3 eye)
{
    const double keep_off = kClearance * s.radius;
    return distanceToSegment(s.center, eye, kClutterFirstCenter) > keep_off &&
           length(kClutterPointLight - s.center) > keep_off;
}

} // namespace

Scene sphereField(int count)
{
    Scene scene;
    scene.camera = as4Camera();
    scene.lights = as4Lights({0.0, 0.0, -kFieldDepth / 2});
    const int columns = int(std::ceil(std::sqrt(double(count))));
    const int rows = (count + columns - 1) / columns;
    const double cell = 2 * halfView(kFieldDepth) / columns; // columns >= rows
    const double radius = 0.5 * kFieldFill * cell;
    for (int k = 0; k < count; ++k) {
        const int column = k % columns, row = k / columns;
        const double x = (column + 0.5 - 0.5 * columns) * cell;
        const double y = (0.5 * rows - row - 0.5) * cell; // row 0 at the top
        scene.spheres.push_back(paletteSphere(std::size_t(k), {x, y, -kFieldDepth}, radius));
    }
    return scene;
}

Scene depthStack(int count)
{
    Scene scene;
    scene.camera = as4Camera();
    scene.lights = as4Lights(kStackPointLight);
    SeededRandom random(kStackSeed);
    for (int k = 0; k < count; ++k) {
        const Vec3 center{random.uniform(-kStackJitter, kStackJitter),
                          random.uniform(-kStackJitter, kStackJitter),
                          kStackFirstZ - kStackSpacing * k};
        scene.spheres.push_back(paletteSphere(std::size_t(k), center, kStackRadius));
    }
    return scene;
}

Scene clutter(int count, unsigned seed)
{
    Scene scene;
    scene.camera = as4Camera();
    scene.lights = as4Lights(kClutterPointLight);
    scene.spheres.push_back(paletteSphere(0, kClutterFirstCenter, kClutterFirstRadius));
    SeededRandom random(seed);
    const double log_min = std::log(kClutterMinRadius), log_max = std::log(kClutterMaxRadius);
    while (int(scene.spheres.size()) < count) {
        const double radius = std::exp(random.uniform(log_min, log_max));
        const Sphere s =
            paletteSphere(scene.spheres.size(), clutterCenter(random, scene.spheres), radius);
        if (clutterAllowed(s, scene.camera.eye))
            scene.spheres.push_back(s);
    }
    scene.spheres.push_back(groundSphere());
    return scene;
}

} // namespace rc::scenes
