#include "host/scene_layout.h"

namespace rc {

static_assert(sizeof(rc_camera) == 7 * 4 * sizeof(float));
static_assert(sizeof(rc_sphere) == 12 * sizeof(float));
static_assert(sizeof(rc_light) == 8 * sizeof(float));

namespace {

void store(float* out, Vec3 v)
{
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}

rc_light packLight(Vec3 vec, Rgb color)
{
    rc_light l{};
    store(l.vec, vec);
    store(l.color, color);
    return l;
}

} // namespace

void layOutCamera(const Camera& c, rc_camera& out)
{
    store(out.eye, c.eye);
    store(out.p00, c.lower_left);
    store(out.pu, c.lower_right - c.lower_left);
    store(out.pv, c.upper_left - c.lower_left);
    store(out.puv, c.lower_left - c.lower_right - c.upper_left + c.upper_right);
}

DeviceScene layOutScene(const Scene& scene)
{
    DeviceScene out;
    layOutCamera(scene.camera, out.camera);
    Rgb ambient;
    for (const auto& a : lightsOf<AmbientLight>(scene))
        ambient = ambient + a.color;
    store(out.camera.ambient, ambient);
    store(out.camera.background, scene.background);

    for (const auto& s : scene.spheres) {
        rc_sphere d{};
        store(d.center, s.center);
        d.radius = float(s.radius);
        store(d.color, s.color);
        d.ka = float(s.material.ka);
        d.kd = float(s.material.kd);
        d.ks = float(s.material.ks);
        d.ksp = float(s.material.ksp);
        d.ksm = float(s.material.ksm);
        out.spheres.push_back(d);
    }
    for (const auto& l : lightsOf<DirectionalLight>(scene))
        out.lights.push_back(packLight(-normalize(l.direction), l.color));
    for (const auto& l : lightsOf<PointLight>(scene))
        out.lights.push_back(packLight(l.position, l.color));
    return out;
}

} // namespace rc
