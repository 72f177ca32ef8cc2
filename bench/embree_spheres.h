// What both Embree baselines share: Embree's device and one scene of the spheres as an
// RTC_GEOMETRY_TYPE_SPHERE_POINT geometry (float4 x, y, z, r), built with
// RTC_BUILD_QUALITY_HIGH (SAH), and the scene flattened to float for the shading loops.
#pragma once

#include "host/image/image.h"
#include "host/scene/scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rc::bench {

struct FlatSphere {
    float cx, cy, cz, r, inv_r, cr, cg, cb, ka, kd, ks, ksp, ksm, krr, krg, krb;
};
struct FlatLight {
    float x, y, z, r, g, b; // directional: the unit vector towards it; point: position
    bool shadows;
};
struct FlatCamera {
    float eye[3], ll[3], ul[3], lr[3], ur[3], ambient[3], background[3];
};

// The scene in float: spheres in index order, the lights by kind, ambient lights summed.
struct FlatScene {
    FlatCamera camera{};
    std::vector<FlatSphere> spheres;
    std::vector<FlatLight> directional, point;
    int max_depth = 0;
};

FlatScene flatScene(const Scene& scene);

class EmbreeSpheres {
public:
    // Builds the BVH; throws RuntimeFailure if Embree reports an error.
    explicit EmbreeSpheres(const Scene& scene);
    ~EmbreeSpheres();
    EmbreeSpheres(const EmbreeSpheres&) = delete;
    EmbreeSpheres& operator=(const EmbreeSpheres&) = delete;

    RTCScene scene() const { return scene_; }

    // The wall time of the BVH build (geometry upload and rtcCommitScene).
    double buildMilliseconds() const { return build_ms_; }

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    double build_ms_ = 0;
};

// A packet is 4x4 pixels: rtcIntersect16's lanes.
inline constexpr int kPacketSide = 4;
inline constexpr int kPacketLanes = kPacketSide * kPacketSide;
inline constexpr int kLaneValid = -1, kLaneInvalid = 0; // rtcIntersect16's lane mask values

// The eye rays of pixels (i0 + l % 4, j0 + l / 4): e + t (P(u, v) - e), P the bilinear
// viewport point of docs/spec.md, "Camera and pixels", at the pixel centre; lanes outside the image
// invalid.
void eyeRays16(const FlatCamera& c, int i0, int j0, int width, int height, RTCRayHit16& rays,
               int* valid);

// Lane l's hit at t along ray `r` on sphere `s`: the point, the unit normal, the unit
// vector back along the ray (v = -normalize(d), as t > 0) and the sphere's Phong material,
// into the lane arrays px..pz, nx..nz, vx..vz, cr, cg, cb, ka, kd, ks, ksp, ksm of `p`.
// Inline, so the callers' `omp simd` loops stay vector.
template <class Lanes>
[[gnu::always_inline]] inline void takeSurface(const RTCRay16& r, int l, float t,
                                               const FlatSphere& s, Lanes& p)
{
    p.px[l] = r.org_x[l] + t * r.dir_x[l];
    p.py[l] = r.org_y[l] + t * r.dir_y[l];
    p.pz[l] = r.org_z[l] + t * r.dir_z[l];
    p.nx[l] = (p.px[l] - s.cx) * s.inv_r;
    p.ny[l] = (p.py[l] - s.cy) * s.inv_r;
    p.nz[l] = (p.pz[l] - s.cz) * s.inv_r;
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
}

// The colour packed as the image stores it: each channel clamped to [0, 1] and rounded.
// Inline, so the shading loops that call it stay SIMD.
[[gnu::always_inline]] inline std::uint32_t channelByte(float v)
{
    constexpr float kChannelMax = 255.0f;
    return std::uint32_t(std::min(std::max(v, 0.0f), 1.0f) * kChannelMax + 0.5f);
}

[[gnu::always_inline]] inline std::uint32_t packedColor(float r, float g, float b)
{
    constexpr std::uint32_t kOpaque = 0xff000000u;
    return kOpaque | channelByte(r) | channelByte(g) << 8 | channelByte(b) << 16;
}

// Stores a packet's 16 colours at pixels (i0.., j0..), those inside the image.
void storePacket(const std::uint32_t* colors, int i0, int j0, int width, int height,
                 std::uint32_t* pixels);

} // namespace rc::bench
