#include "host/reference/reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rc {

Vec3 referenceViewportPoint(const Camera& c, int width, int height, int i, int j)
{
    const double u = (i + 0.5) / width;
    const double v = (j + 0.5) / height;
    // P(u,v) = (1-u)[(1-v)LL + v UL] + u[(1-v)LR + v UR]   (assignment, formula 4)
    return (1 - u) * ((1 - v) * c.lower_left + v * c.upper_left) +
           u * ((1 - v) * c.lower_right + v * c.upper_right);
}

namespace {

// The roots t of |o + t d - c| = R that count for `ray`: both of the quadratic for a
// sphere the ray does not leave, only the one other than 0 for the sphere it leaves.
struct SphereRoots {
    int count = 0;
    double t[2] = {0, 0}; // ascending
};

SphereRoots sphereRoots(const Scene& scene, const ReferenceRay& ray, std::size_t k)
{
    const Sphere& s = scene.spheres[k];
    const Vec3 d = ray.direction;
    const Vec3 oc = ray.origin - s.center;
    const double dd = dot(d, d);
    const double b = dot(d, oc);
    if (ray.leaving == k) // o on the surface: |oc|^2 = R^2, so the roots are 0 and -2b/dd
        return {1, {-2 * b / dd, 0}};
    const double disc = b * b - dd * (dot(oc, oc) - s.radius * s.radius);
    if (disc < 0)
        return {};
    const double root = std::sqrt(disc);
    return {2, {(-b - root) / dd, (-b + root) / dd}};
}

} // namespace

std::optional<RayHit> referenceClosestHit(const Scene& scene, const ReferenceRay& ray)
{
    std::optional<RayHit> nearest;
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const SphereRoots roots = sphereRoots(scene, ray, k);
        for (int i = 0; i < roots.count; ++i) {
            const double t = roots.t[i];
            if (t > 0) { // the nearest of this sphere's roots ahead (eye inside: the far one)
                if (!nearest || t < nearest->t)
                    nearest = RayHit{t, k};
                break;
            }
        }
    }
    return nearest;
}

// A light on a sphere's surface puts a root at t_max itself, which rounding moves to
// either side; "strictly between" (docs/spec.md) leaves it out. A root's absolute error is
// a few roundings of |o - c| + R |d| (what it is formed from, in units of d), so a root
// within kEndpointRoundings of those of t_max is the light's own point.
constexpr double kEndpointRoundings = 64;

bool referenceOccluded(const Scene& scene, const ReferenceRay& ray, double t_max)
{
    const double unit = std::numeric_limits<double>::epsilon();
    const double d_length = length(ray.direction);
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const SphereRoots roots = sphereRoots(scene, ray, k);
        const Sphere& s = scene.spheres[k];
        const double scale = (length(ray.origin - s.center) + s.radius) / d_length;
        const double before_light = t_max - kEndpointRoundings * unit * scale;
        for (int i = 0; i < roots.count; ++i)
            if (roots.t[i] > 0 && roots.t[i] < before_light)
                return true;
    }
    return false;
}

std::optional<RayHit> referenceIntersect(const Scene& scene, Vec3 e, Vec3 d)
{
    return referenceClosestHit(scene, {e, d, std::nullopt});
}

namespace {

// The Phong terms of one light, with l the unit vector towards it.
Rgb phongLight(const Sphere& s, Vec3 n, Vec3 v, Vec3 l, Rgb intensity)
{
    const Material& m = s.material;
    const Rgb white{1, 1, 1};
    const Rgb specular_color = m.ksm * s.color + (1 - m.ksm) * white;
    const Vec3 r = -l + 2 * dot(l, n) * n;
    const double diffuse = m.kd * std::max(dot(l, n), 0.0);
    const double specular = m.ks * std::pow(std::max(dot(r, v), 0.0), m.ksp);
    return diffuse * (s.color * intensity) + specular * (specular_color * intensity);
}

// The shadow ray from p (on sphere `leaving`) towards a light, and how far it runs: the
// open segment to a point light (t < 1), the open ray towards a directional one.
struct ShadowRay {
    ReferenceRay ray;
    double t_max;
};

// rho at the hit `hit` of `ray`: ambient, each light it sees, and the mirror's share.
Rgb shadeHit(const Scene& scene, const ReferenceRay& ray, const RayHit& hit, int depth)
{
    const Sphere& s = scene.spheres[hit.sphere];
    const Vec3 p = ray.origin + hit.t * ray.direction;
    const Vec3 n = (1.0 / s.radius) * (p - s.center);
    const Vec3 v = normalize(ray.origin - p);
    const auto visible = [&](const ShadowRay& shadow) {
        return !referenceOccluded(scene, shadow.ray, shadow.t_max);
    };

    Rgb rho;
    for (const Light& light : scene.lights) {
        if (const auto* a = std::get_if<AmbientLight>(&light))
            rho = rho + s.material.ka * (s.color * a->color);
        if (const auto* d = std::get_if<DirectionalLight>(&light)) {
            const ShadowRay shadow{{p, -d->direction, hit.sphere},
                                   std::numeric_limits<double>::infinity()};
            if (!d->shadows || visible(shadow))
                rho = rho + phongLight(s, n, v, normalize(-d->direction), d->color);
        }
        if (const auto* q = std::get_if<PointLight>(&light)) {
            const ShadowRay shadow{{p, q->position - p, hit.sphere}, 1.0};
            if (!q->shadows || visible(shadow))
                rho = rho + phongLight(s, n, v, normalize(q->position - p), q->color);
        }
    }
    if (depth < scene.max_depth && isMirror(s.material)) {
        const Vec3 d = ray.direction;
        const ReferenceRay mirror{p, d - 2 * dot(d, n) * n, hit.sphere};
        rho = rho + s.material.kr * referenceRadiance(scene, mirror, depth + 1);
    }
    return rho;
}

} // namespace

Rgb referenceRadiance(const Scene& scene, const ReferenceRay& ray, int depth)
{
    const auto hit = referenceClosestHit(scene, ray);
    return hit ? shadeHit(scene, ray, *hit, depth) : scene.background;
}

Rgb referenceColor(const Scene& scene, int width, int height, int i, int j)
{
    const Vec3 e = scene.camera.eye;
    const Vec3 d = referenceViewportPoint(scene.camera, width, height, i, j) - e;
    return referenceRadiance(scene, {e, d, std::nullopt}, 0);
}

std::uint8_t referenceChannelByte(double value)
{
    constexpr double kChannelMax = 255.0;
    return std::uint8_t(std::lround(kChannelMax * std::clamp(value, 0.0, 1.0)));
}

void writeReferencePixel(const Scene& scene, int i, int j, Image& image)
{
    constexpr std::uint8_t kOpaque = 255;
    const Rgb c = referenceColor(scene, image.width, image.height, i, j);
    std::uint8_t* p = image.pixel(i, j);
    p[0] = referenceChannelByte(c.x);
    p[1] = referenceChannelByte(c.y);
    p[2] = referenceChannelByte(c.z);
    p[3] = kOpaque;
}

Image renderReference(const Scene& scene, int width, int height)
{
    Image image(width, height);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
            writeReferencePixel(scene, i, j, image);
    return image;
}

} // namespace rc
