#include "host/accel/shadow_casters.h"

#include <algorithm>
#include <optional>

namespace rc {

namespace {

// Room for the kernel's float rounding, far beyond it (a few roundings of the lengths
// involved, at 6e-8 each): each reach widened by this share of the lengths it is formed
// from and of the magnitudes of the points, since the kernel holds centres and lights in
// float at their own coordinates, rounded by their size.
constexpr double kReachSlack = 1e-4;

// Where a light is: a point (a point light) or the unit direction towards it, without end
// (a directional light).
struct LightShape {
    Vec3 at;
    bool endless = false;
};

// Golden-section steps for the nearest approach to a point light's hull: the bracket
// shrinks to 0.618^60 of [0, 1], far below the slack.
constexpr int kHullSearchSteps = 60;
constexpr double kGoldenRatio = 0.6180339887498949;

// How large the coordinates are that the kernel rounds: the centres, and a point light.
double magnitudes(const Sphere& i, const Sphere& j, const LightShape& light)
{
    return length(i.center) + length(j.center) + (light.endless ? 0.0 : length(light.at));
}

// The capsule of radius r_i about the segment from c_i to a point light, or about the ray
// from c_i towards a directional light, holds the hull of sphere i and the light; for a
// directional light it is that hull. Whether sphere j comes within r_j of it.
bool nearLightPath(const Sphere& i, const Sphere& j, const LightShape& light)
{
    const Vec3 q = j.center - i.center;
    const Vec3 along = light.endless ? light.at : light.at - i.center;
    const double length2 = dot(along, along);
    double s = length2 > 0 ? std::max(dot(q, along) / length2, 0.0) : 0;
    if (!light.endless)
        s = std::min(s, 1.0);
    const double reach = i.radius + j.radius;
    const double span = length(q) + length(along) + reach + magnitudes(i, j, light);
    return length(q - s * along) <= reach + kReachSlack * span;
}

// Whether sphere j comes within r_j of the hull of sphere i and point light L: the union
// over s in [0, 1] of the balls about c_i + s (L - c_i) of radius (1 - s) r_i, whose
// distance from c_j, |q - s v| - (1 - s) r_i with q = c_j - c_i and v = L - c_i, is convex
// in s.
bool nearPointLightHull(const Sphere& i, const Sphere& j, Vec3 light)
{
    const Vec3 q = j.center - i.center;
    const Vec3 v = light - i.center;
    const auto distance = [&](double s) { return length(q - s * v) - (1 - s) * i.radius; };
    double lo = 0, hi = 1;
    for (int step = 0; step < kHullSearchSteps; ++step) {
        const double a = hi - kGoldenRatio * (hi - lo), b = lo + kGoldenRatio * (hi - lo);
        if (distance(a) < distance(b))
            hi = b;
        else
            lo = a;
    }
    const double nearest = std::min({distance(0), distance(1), distance(0.5 * (lo + hi))});
    const double span = length(q) + length(v) + i.radius + j.radius + magnitudes(i, j, {light});
    return nearest <= j.radius + kReachSlack * span;
}

// Whether sphere `j` can hide the light from some point of sphere `i` (i != j).
bool canHide(const Sphere& i, const Sphere& j, const LightShape& light)
{
    return nearLightPath(i, j, light) && (light.endless || nearPointLightHull(i, j, light.at));
}

std::vector<std::uint32_t> castersOf(const Scene& scene, const LightShape& light)
{
    std::vector<std::uint32_t> out;
    const std::size_t n = scene.spheres.size();
    for (std::size_t j = 0; j < n; ++j) {
        bool hides = n > kMostCasterTestSpheres;
        for (std::size_t i = 0; i < n && !hides; ++i)
            hides = i != j && canHide(scene.spheres[i], scene.spheres[j], light);
        if (hides)
            out.push_back(std::uint32_t(j));
    }
    return out;
}

void addLight(ShadowCasters& casters, const Scene& scene, std::optional<LightShape> light)
{
    if (light) {
        const std::vector<std::uint32_t> listed = castersOf(scene, *light);
        casters.spheres.insert(casters.spheres.end(), listed.begin(), listed.end());
    }
    casters.offsets.push_back(std::uint32_t(casters.spheres.size()));
}

} // namespace

ShadowCasters findShadowCasters(const Scene& scene)
{
    ShadowCasters casters;
    casters.offsets.push_back(0);
    for (const DirectionalLight& l : lightsOf<DirectionalLight>(scene))
        addLight(casters, scene,
                 l.shadows ? std::optional<LightShape>({-normalize(l.direction), true})
                           : std::nullopt);
    for (const PointLight& l : lightsOf<PointLight>(scene))
        addLight(casters, scene,
                 l.shadows ? std::optional<LightShape>({l.position, false}) : std::nullopt);
    return casters;
}

} // namespace rc
