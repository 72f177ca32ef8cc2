#include "bench/embree_baseline.h"

#include "bench/light_terms.h"

#include <cmath>
#include <cstdint>

namespace rc::bench {

namespace {

constexpr int kLanes = kPacketLanes;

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

// The hit point, normal, view vector and material of each lane's nearest sphere.
void packetSurfaces(const FlatSphere* spheres, Packet& p)
{
    const RTCRay16& r = p.rays.ray;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const bool hit =
            p.valid[l] == kLaneValid && p.rays.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
        p.hit[l] = hit;
        const FlatSphere& s = spheres[hit ? p.rays.hit.primID[l] : 0];
        takeSurface(r, l, hit ? r.tfar[l] : 0.0f, s, p);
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
        out[l] = p.hit[l] ? packedColor(r, g, b) : background;
    }
}

} // namespace

EmbreeBaseline::EmbreeBaseline(const Scene& scene) : spheres_(scene), flat_(flatScene(scene)) {}

void EmbreeBaseline::render(int width, int height, Image& out) const
{
    if (out.width != width || out.height != height)
        out = Image(width, height);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.rgba.data());
    const int columns = (width + kPacketSide - 1) / kPacketSide;
    const int rows = (height + kPacketSide - 1) / kPacketSide;
    const long packets = long(columns) * rows;
    const FlatCamera& camera = flat_.camera;
    const std::uint32_t background =
        packedColor(camera.background[0], camera.background[1], camera.background[2]);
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
            eyeRays16(camera, i0, j0, width, height, p.rays, p.valid);
            rtcIntersect16(p.valid, spheres_.scene(), &context, &p.rays);
            packetSurfaces(flat_.spheres.data(), p);
            for (const FlatLight& l : flat_.directional)
                packetDirectional(l, p);
            for (const FlatLight& l : flat_.point)
                packetPoint(l, p);
            packetColors(camera, p, background, colors);
            storePacket(colors, i0, j0, width, height, pixels);
        }
    }
}

} // namespace rc::bench
