// What both Embree baselines share: Embree's device and one scene of the spheres as an
// RTC_GEOMETRY_TYPE_SPHERE_POINT geometry (float4 x, y, z, r), built with
// RTC_BUILD_QUALITY_HIGH (SAH), and the scene flattened to float for the shading loops.
#pragma once

#include "host/image/image.h"
#include "host/scene/scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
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
// viewport point of spec-notes' formula 4 at the pixel centre; lanes outside the image
// invalid.
void eyeRays16(const FlatCamera& c, int i0, int j0, int width, int height, RTCRayHit16& rays,
               int* valid);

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
