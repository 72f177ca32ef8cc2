#include "bench/embree_baseline.h"

#include "bench/light_terms.h"
#include "host/errors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

namespace rc::bench {

namespace {

using FlatSphere = EmbreeBaseline::FlatSphere;
using FlatLight = EmbreeBaseline::FlatLight;
using FlatCamera = EmbreeBaseline::FlatCamera;

constexpr int kPacketSide = 4; // a packet is 4x4 pixels
constexpr int kLanes = kPacketSide * kPacketSide;
constexpr int kValid = -1, kInvalid = 0; // rtcIntersect16's lane mask values
constexpr float kChannelMax = 255.0f;
constexpr std::uint32_t kOpaque = 0xff000000u;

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

[[gnu::always_inline]] inline std::uint32_t toByte(float v)
{
    return std::uint32_t(std::min(std::max(v, 0.0f), 1.0f) * kChannelMax + 0.5f);
}

std::uint32_t packedColor(const float* rgb)
{
    return kOpaque | toByte(rgb[0]) | toByte(rgb[1]) << 8 | toByte(rgb[2]) << 16;
}

// One packet's rays, then its hits' shading inputs, then its colour sums: structure of
// arrays, one array per quantity, so every step below is one vectorisable loop.
struct alignas(64) Packet {
    RTCRayHit16 rays;
    int valid[kLanes];
    int hit[kLanes];
    float px[kLanes], py[kLanes], pz[kLanes], nx[kLanes], ny[kLanes], nz[kLanes];
    float vx[kLanes], vy[kLanes], vz[kLanes];
    float cr[kLanes], cg[kLanes], cb[kLanes], ka[kLanes], kd[kLanes], ks[kLanes], ksp[kLanes],
        ksm[kLanes];
    float diff[3][kLanes], spec[3][kLanes];
};

// The rays of pixels (i0 + l % 4, j0 + l / 4): e + t (P(u, v) - e) with P the bilinear
// viewport point of spec-notes' formula 4 at the pixel centre.
void packetRays(const FlatCamera& c, int i0, int j0, int width, int height, Packet& p)
{
    const float inv_w = 1.0f / float(width), inv_h = 1.0f / float(height);
    RTCRay16& r = p.rays.ray;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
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
        p.rays.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
        p.valid[l] = (i < width) & (j < height) ? kValid : kInvalid;
    }
}

// The hit point, normal, view vector and material of each lane's nearest sphere.
void packetSurfaces(const FlatCamera& c, const FlatSphere* spheres, Packet& p)
{
    const RTCRay16& r = p.rays.ray;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const bool hit = p.valid[l] == kValid && p.rays.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
        p.hit[l] = hit;
        const FlatSphere& s = spheres[hit ? p.rays.hit.primID[l] : 0];
        const float t = hit ? r.tfar[l] : 0.0f;
        p.px[l] = c.eye[0] + t * r.dir_x[l];
        p.py[l] = c.eye[1] + t * r.dir_y[l];
        p.pz[l] = c.eye[2] + t * r.dir_z[l];
        p.nx[l] = (p.px[l] - s.cx) * s.inv_r;
        p.ny[l] = (p.py[l] - s.cy) * s.inv_r;
        p.nz[l] = (p.pz[l] - s.cz) * s.inv_r;
        // v = normalize(e - p) = -normalize(d), as t > 0
        const float inv_d = 1.0f / std::sqrt(r.dir_x[l] * r.dir_x[l] + r.dir_y[l] * r.dir_y[l] +
                                             r.dir_z[l] * r.dir_z[l]);
        p.vx[l] = -r.dir_x[l] * inv_d;
        p.vy[l] = -r.dir_y[l] * inv_d;
        p.vz[l] = -r.dir_z[l] * inv_d;
        p.cr[l] = s.cr;
        p.cg[l] = s.cg;
        p.cb[l] = s.cb;
        p.ka[l] = s.ka;
        p.kd[l] = s.kd;
        p.ks[l] = s.ks;
        p.ksp[l] = s.ksp;
        p.ksm[l] = s.ksm;
        for (int a = 0; a < 3; ++a)
            p.diff[a][l] = p.spec[a][l] = 0.0f;
    }
}

// The Lambert and highlight factors of one light whose unit vector towards it is l.
[[gnu::always_inline]] inline void addLight(const FlatLight& light, float lx, float ly, float lz,
                                            int l, Packet& p)
{
    addLightTerms(light, lx, ly, lz, p.vx[l], p.vy[l], p.vz[l], l, p);
}

void packetDirectional(const FlatLight& light, Packet& p)
{
#pragma omp simd
    for (int l = 0; l < kLanes; ++l)
        addLight(light, light.x, light.y, light.z, l, p);
}

void packetPoint(const FlatLight& light, Packet& p)
{
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const float lx = light.x - p.px[l], ly = light.y - p.py[l], lz = light.z - p.pz[l];
        const float inv = 1.0f / std::sqrt(lx * lx + ly * ly + lz * lz);
        addLight(light, lx * inv, ly * inv, lz * inv, l, p);
    }
}

// rho = ka C A + kd C sum(I max(l.n, 0)) + ks S sum(I max(r.v, 0)^ksp), S = ksm C + (1 - ksm).
void packetColors(const FlatCamera& c, const Packet& p, std::uint32_t background,
                  std::uint32_t* out)
{
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const float white = 1.0f - p.ksm[l];
        const float r = p.cr[l] * (p.ka[l] * c.ambient[0] + p.kd[l] * p.diff[0][l]) +
                        p.ks[l] * (p.ksm[l] * p.cr[l] + white) * p.spec[0][l];
        const float g = p.cg[l] * (p.ka[l] * c.ambient[1] + p.kd[l] * p.diff[1][l]) +
                        p.ks[l] * (p.ksm[l] * p.cg[l] + white) * p.spec[1][l];
        const float b = p.cb[l] * (p.ka[l] * c.ambient[2] + p.kd[l] * p.diff[2][l]) +
                        p.ks[l] * (p.ksm[l] * p.cb[l] + white) * p.spec[2][l];
        const std::uint32_t lit = kOpaque | toByte(r) | toByte(g) << 8 | toByte(b) << 16;
        out[l] = p.hit[l] ? lit : background;
    }
}

void packetStore(const std::uint32_t* colors, int i0, int j0, int width, int height,
                 std::uint32_t* pixels)
{
    const int columns = std::min(kPacketSide, width - i0);
    const int rows = std::min(kPacketSide, height - j0);
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < columns; ++x)
            pixels[std::size_t(j0 + y) * width + i0 + x] = colors[y * kPacketSide + x];
}

} // namespace

EmbreeBaseline::EmbreeBaseline(const Scene& scene)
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

    const Camera& c = scene.camera;
    store(camera_.eye, c.eye);
    store(camera_.ll, c.lower_left);
    store(camera_.ul, c.upper_left);
    store(camera_.lr, c.lower_right);
    store(camera_.ur, c.upper_right);
    Rgb ambient;
    for (const auto& a : lightsOf<AmbientLight>(scene))
        ambient = ambient + a.color;
    store(camera_.ambient, ambient);
    store(camera_.background, scene.background);
    for (const auto& s : scene.spheres)
        spheres_.push_back({float(s.center.x), float(s.center.y), float(s.center.z),
                            float(1 / s.radius), float(s.color.x), float(s.color.y),
                            float(s.color.z), float(s.material.ka), float(s.material.kd),
                            float(s.material.ks), float(s.material.ksp), float(s.material.ksm)});
    for (const auto& l : lightsOf<DirectionalLight>(scene)) {
        const Vec3 toward = -normalize(l.direction);
        directional_.push_back({float(toward.x), float(toward.y), float(toward.z), float(l.color.x),
                                float(l.color.y), float(l.color.z)});
    }
    for (const auto& l : lightsOf<PointLight>(scene))
        point_.push_back({float(l.position.x), float(l.position.y), float(l.position.z),
                          float(l.color.x), float(l.color.y), float(l.color.z)});
}

EmbreeBaseline::~EmbreeBaseline()
{
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
}

void EmbreeBaseline::render(int width, int height, Image& out) const
{
    if (out.width != width || out.height != height)
        out = Image(width, height);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.rgba.data());
    const int columns = (width + kPacketSide - 1) / kPacketSide;
    const int rows = (height + kPacketSide - 1) / kPacketSide;
    const long packets = long(columns) * rows;
    const std::uint32_t background = packedColor(camera_.background);
#pragma omp parallel
    {
        Packet p;
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        std::uint32_t colors[kLanes];
#pragma omp for schedule(dynamic, 64)
        for (long k = 0; k < packets; ++k) {
            const int i0 = int(k % columns) * kPacketSide, j0 = int(k / columns) * kPacketSide;
            packetRays(camera_, i0, j0, width, height, p);
            rtcIntersect16(p.valid, scene_, &context, &p.rays);
            packetSurfaces(camera_, spheres_.data(), p);
            for (const FlatLight& l : directional_)
                packetDirectional(l, p);
            for (const FlatLight& l : point_)
                packetPoint(l, p);
            packetColors(camera_, p, background, colors);
            packetStore(colors, i0, j0, width, height, pixels);
        }
    }
}

} // namespace rc::bench
