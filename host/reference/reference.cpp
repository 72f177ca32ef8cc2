#include "host/reference/reference.h"

#include <algorithm>
#include <cmath>

namespace rc {

Vec3 referenceViewportPoint(const Camera& c, int width, int height, int i, int j)
{
    const double u = (i + 0.5) / width;
    const double v = (j + 0.5) / height;
    // P(u,v) = (1-u)[(1-v)LL + v UL] + u[(1-v)LR + v UR]   (assignment, formula 4)
    return (1 - u) * ((1 - v) * c.lower_left + v * c.upper_left) +
           u * ((1 - v) * c.lower_right + v * c.upper_right);
}

std::optional<RayHit> referenceIntersect(const Scene& scene, Vec3 e, Vec3 d)
{
    std::optional<RayHit> nearest;
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const Sphere& s = scene.spheres[k];
        const Vec3 ec = e - s.center;
        const double dd = dot(d, d);
        const double b = dot(d, ec);
        const double disc = b * b - dd * (dot(ec, ec) - s.radius * s.radius);
        if (disc < 0)
            continue;
        const double root = std::sqrt(disc);
        const double t_near = (-b - root) / dd;
        const double t_far = (-b + root) / dd;
        const double t = t_near > 0 ? t_near : t_far; // eye inside: the far root
        if (t > 0 && (!nearest || t < nearest->t))
            nearest = RayHit{t, k};
    }
    return nearest;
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

} // namespace

Rgb referenceColor(const Scene& scene, int width, int height, int i, int j)
{
    const Vec3 e = scene.camera.eye;
    const Vec3 d = referenceViewportPoint(scene.camera, width, height, i, j) - e;
    const auto hit = referenceIntersect(scene, e, d);
    if (!hit)
        return scene.background;

    const Sphere& s = scene.spheres[hit->sphere];
    const Vec3 p = e + hit->t * d;
    const Vec3 n = (1.0 / s.radius) * (p - s.center);
    const Vec3 v = normalize(e - p);

    Rgb rho;
    for (const Light& light : scene.lights) {
        if (const auto* a = std::get_if<AmbientLight>(&light))
            rho = rho + s.material.ka * (s.color * a->color);
        if (const auto* d = std::get_if<DirectionalLight>(&light))
            rho = rho + phongLight(s, n, v, normalize(-d->direction), d->color);
        if (const auto* q = std::get_if<PointLight>(&light))
            rho = rho + phongLight(s, n, v, normalize(q->position - p), q->color);
    }
    return rho;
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
