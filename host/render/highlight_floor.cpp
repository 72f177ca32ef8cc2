#include "host/render/highlight_floor.h"

#include <algorithm>
#include <cmath>

namespace rc {

namespace {

double largestChannel(const Rgb& c)
{
    return std::max({c.x, c.y, c.z});
}

// The largest ks S over the spheres and any metalness.
double largestSpecularReflectance(const Scene& scene)
{
    double most = 0;
    for (const Sphere& s : scene.spheres)
        most = std::max(most, s.material.ks * std::max(1.0, largestChannel(s.color)));
    return most;
}

double largestLightIntensity(const Scene& scene)
{
    double most = 0;
    for (const DirectionalLight& l : lightsOf<DirectionalLight>(scene))
        most = std::max(most, largestChannel(l.color));
    for (const PointLight& l : lightsOf<PointLight>(scene))
        most = std::max(most, largestChannel(l.color));
    return most;
}

} // namespace

int highlightFloorLog2(const Scene& scene)
{
    const double scale = largestSpecularReflectance(scene) * largestLightIntensity(scene);
    if (!(scale > 1))
        return kHighlightDroppedLog2;
    return kHighlightDroppedLog2 - int(std::ceil(std::log2(scale)));
}

} // namespace rc
