#include "host/render/scene_layout.h"

namespace rc {

static_assert(sizeof(rc_camera_f32) == 7 * 4 * sizeof(float));
static_assert(sizeof(rc_sphere_f32) == 12 * sizeof(float));
static_assert(sizeof(rc_light_f32) == 8 * sizeof(float));
static_assert(sizeof(rc_camera_f64) == 7 * 4 * sizeof(double));
static_assert(sizeof(rc_sphere_f64) == 12 * sizeof(double));
static_assert(sizeof(rc_light_f64) == 8 * sizeof(double));

namespace {

template <class Real> void store(Real* out, Vec3 v)
{
    out[0] = Real(v.x);
    out[1] = Real(v.y);
    out[2] = Real(v.z);
}

template <class Real> typename SceneLayout<Real>::Light packLight(Vec3 vec, Rgb color)
{
    typename SceneLayout<Real>::Light l{};
    store(l.vec, vec);
    store(l.color, color);
    return l;
}

} // namespace

template <class Real> typename SceneLayout<Real>::Camera layOutCamera(const Scene& scene)
{
    typename SceneLayout<Real>::Camera out{};
    const Camera& c = scene.camera;
    store(out.eye, c.eye);
    store(out.p00, c.lower_left);
    store(out.pu, c.lower_right - c.lower_left);
    store(out.pv, c.upper_left - c.lower_left);
    store(out.puv, c.lower_left - c.lower_right - c.upper_left + c.upper_right);
    Rgb ambient;
    for (const auto& a : lightsOf<AmbientLight>(scene))
        ambient = ambient + a.color;
    store(out.ambient, ambient);
    store(out.background, scene.background);
    return out;
}

template <class Real> DeviceScene<Real> layOutScene(const Scene& scene)
{
    DeviceScene<Real> out;
    out.camera = layOutCamera<Real>(scene);
    for (const auto& s : scene.spheres) {
        typename SceneLayout<Real>::Sphere d{};
        store(d.center, s.center);
        d.radius = Real(s.radius);
        store(d.color, s.color);
        d.ka = Real(s.material.ka);
        d.kd = Real(s.material.kd);
        d.ks = Real(s.material.ks);
        d.ksp = Real(s.material.ksp);
        d.ksm = Real(s.material.ksm);
        out.spheres.push_back(d);
    }
    for (const auto& l : lightsOf<DirectionalLight>(scene))
        out.lights.push_back(packLight<Real>(-normalize(l.direction), l.color));
    for (const auto& l : lightsOf<PointLight>(scene))
        out.lights.push_back(packLight<Real>(l.position, l.color));
    return out;
}

template DeviceScene<float> layOutScene<float>(const Scene&);
template DeviceScene<double> layOutScene<double>(const Scene&);
template SceneLayout<float>::Camera layOutCamera<float>(const Scene&);
template SceneLayout<double>::Camera layOutCamera<double>(const Scene&);

} // namespace rc
