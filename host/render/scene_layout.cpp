#include "host/render/scene_layout.h"

namespace rc {

static_assert(sizeof(rc_camera_f32) == 7 * 4 * sizeof(float));
static_assert(sizeof(rc_sphere_f32) == 12 * sizeof(float));
static_assert(sizeof(rc_light_f32) == 8 * sizeof(float));
static_assert(sizeof(rc_camera_f64) == 7 * 4 * sizeof(double));
static_assert(sizeof(rc_sphere_f64) == 12 * sizeof(double));
static_assert(sizeof(rc_light_f64) == 8 * sizeof(double));
static_assert(sizeof(rc_camera_lo) == 5 * 4 * sizeof(float));
static_assert(sizeof(rc_sphere_lo) == 5 * sizeof(float));
static_assert(sizeof(rc_bvh_node) == 8 * sizeof(float));
static_assert(sizeof(rc_light_lo) == 4 * sizeof(float));

namespace {

template <class Real> void store(Real* out, Vec3 v)
{
    out[0] = Real(v.x);
    out[1] = Real(v.y);
    out[2] = Real(v.z);
}

template <class Real> typename SceneLayout<Real>::Light packLight(Vec3 vec, Rgb color, bool shadows)
{
    typename SceneLayout<Real>::Light l{};
    store(l.vec, vec);
    store(l.color, color);
    l.shadows = Real(shadows ? 1 : 0);
    return l;
}

// What float(value) drops of value.
float remainder(double value)
{
    return float(value - double(float(value)));
}

template <std::size_t N> void storeRemainders(float (&out)[N], const double (&in)[N])
{
    for (std::size_t k = 0; k < N; ++k)
        out[k] = remainder(in[k]);
}

void storeRemainders(float* out, Vec3 v)
{
    out[0] = remainder(v.x);
    out[1] = remainder(v.y);
    out[2] = remainder(v.z);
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
        out.lights.push_back(packLight<Real>(-normalize(l.direction), l.color, l.shadows));
    for (const auto& l : lightsOf<PointLight>(scene))
        out.lights.push_back(packLight<Real>(l.position, l.color, l.shadows));
    if (castsShadows(scene) || reflects(scene))
        for (const auto& s : scene.spheres) {
            const Real kr[kMirrorReals] = {Real(s.material.kr.x), Real(s.material.kr.y),
                                           Real(s.material.kr.z), Real(0)};
            out.mirrors.insert(out.mirrors.end(), std::begin(kr), std::end(kr));
        }
    return out;
}

rc_camera_lo layOutCameraRemainders(const Scene& scene)
{
    const rc_camera_f64 exact = layOutCamera<double>(scene); // the float layout rounds this
    rc_camera_lo out{};
    storeRemainders(out.eye, exact.eye);
    storeRemainders(out.p00, exact.p00);
    storeRemainders(out.pu, exact.pu);
    storeRemainders(out.pv, exact.pv);
    storeRemainders(out.puv, exact.puv);
    return out;
}

SceneRemainders layOutRemainders(const Scene& scene, const std::vector<bool>& extended)
{
    SceneRemainders out;
    out.camera = layOutCameraRemainders(scene);
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const Sphere& s = scene.spheres[k];
        rc_sphere_lo lo{};
        storeRemainders(lo.center, s.center);
        lo.radius = remainder(s.radius);
        lo.extended = k < extended.size() && extended[k] ? 1u : 0u;
        out.spheres.push_back(lo);
    }
    out.lights.resize(lightsOf<DirectionalLight>(scene).size());
    for (const auto& l : lightsOf<PointLight>(scene)) {
        rc_light_lo lo{};
        storeRemainders(lo.vec, l.position);
        out.lights.push_back(lo);
    }
    return out;
}

template DeviceScene<float> layOutScene<float>(const Scene&);
template DeviceScene<double> layOutScene<double>(const Scene&);
template SceneLayout<float>::Camera layOutCamera<float>(const Scene&);
template SceneLayout<double>::Camera layOutCamera<double>(const Scene&);

} // namespace rc
