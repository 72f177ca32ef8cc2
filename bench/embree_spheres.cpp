#include "bench/embree_spheres.h"

#include "host/errors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace rc::bench {

namespace {

void store(float* out, Vec3 v)
{
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}

void throwIfFailed(RTCDevice device, const char* step)
{
    const RTCError error = rtcGetDeviceError(device);
    if (error != RTC_ERROR_NONE)
        throw RuntimeFailure(std::string("Embree failed in ") + step + " (error " +
                             std::to_string(int(error)) + ")");
}

FlatLight flatLight(Vec3 v, Rgb color, bool shadows)
{
    return {float(v.x),     float(v.y),     float(v.z), float(color.x),
            float(color.y), float(color.z), shadows};
}

} // namespace

FlatScene flatScene(const Scene& scene)
{
    FlatScene f;
    const Camera& c = scene.camera;
    store(f.camera.eye, c.eye);
    store(f.camera.ll, c.lower_left);
    store(f.camera.ul, c.upper_left);
    store(f.camera.lr, c.lower_right);
    store(f.camera.ur, c.upper_right);
    Rgb ambient;
    for (const auto& a : lightsOf<AmbientLight>(scene))
        ambient = ambient + a.color;
    store(f.camera.ambient, ambient);
    store(f.camera.background, scene.background);
    for (const auto& s : scene.spheres) {
        const Material& m = s.material;
        f.spheres.push_back({float(s.center.x), float(s.center.y), float(s.center.z),
                             float(s.radius), float(1 / s.radius), float(s.color.x),
                             float(s.color.y), float(s.color.z), float(m.ka), float(m.kd),
                             float(m.ks), float(m.ksp), float(m.ksm), float(m.kr.x), float(m.kr.y),
                             float(m.kr.z)});
    }
    for (const auto& l : lightsOf<DirectionalLight>(scene))
        f.directional.push_back(flatLight(-normalize(l.direction), l.color, l.shadows));
    for (const auto& l : lightsOf<PointLight>(scene))
        f.point.push_back(flatLight(l.position, l.color, l.shadows));
    f.max_depth = reflects(scene) ? scene.max_depth : 0;
    return f;
}

EmbreeSpheres::EmbreeSpheres(const Scene& scene)
{
    const auto start = std::chrono::steady_clock::now();
    device_ = rtcNewDevice(nullptr);
    if (!device_)
        throw RuntimeFailure("Embree: rtcNewDevice failed (error " +
                             std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                4 * sizeof(float), scene.spheres.size()));
    throwIfFailed(device_, "rtcSetNewGeometryBuffer");
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const Sphere& s = scene.spheres[k];
        store(vertices + 4 * k, s.center);
        vertices[4 * k + 3] = float(s.radius);
    }
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
    throwIfFailed(device_, "rtcCommitScene");
    build_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

EmbreeSpheres::~EmbreeSpheres()
{
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
}

void eyeRays16(const FlatCamera& c, int i0, int j0, int width, int height, RTCRayHit16& rays,
               int* valid)
{
    const float inv_w = 1.0f / float(width), inv_h = 1.0f / float(height);
    RTCRay16& r = rays.ray;
#pragma omp simd
    for (int l = 0; l < kPacketLanes; ++l) {
        const int i = i0 + l % kPacketSide, j = j0 + l / kPacketSide;
        const float u = (float(i) + 0.5f) * inv_w, v = (float(j) + 0.5f) * inv_h;
        float d[3];
        for (int a = 0; a < 3; ++a) {
            const float left = (1 - v) * c.ll[a] + v * c.ul[a];
            const float right = (1 - v) * c.lr[a] + v * c.ur[a];
            d[a] = (1 - u) * left + u * right - c.eye[a];
        }
        r.org_x[l] = c.eye[0];
        r.org_y[l] = c.eye[1];
        r.org_z[l] = c.eye[2];
        r.dir_x[l] = d[0];
        r.dir_y[l] = d[1];
        r.dir_z[l] = d[2];
        r.tnear[l] = 0.0f;
        r.tfar[l] = INFINITY;
        r.time[l] = 0.0f;
        r.mask[l] = ~0u;
        r.id[l] = unsigned(l);
        r.flags[l] = 0;
        rays.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
        valid[l] = (i < width) & (j < height) ? kLaneValid : kLaneInvalid;
    }
}

void storePacket(const std::uint32_t* colors, int i0, int j0, int width, int height,
                 std::uint32_t* pixels)
{
    const int columns = std::min(kPacketSide, width - i0);
    const int rows = std::min(kPacketSide, height - j0);
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < columns; ++x)
            pixels[std::size_t(j0 + y) * width + i0 + x] = colors[y * kPacketSide + x];
}

} // namespace rc::bench
