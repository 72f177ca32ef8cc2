#include "bench/embree_tracer.h"

#include "bench/light_terms.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace rc::bench {

namespace {

constexpr int kLanes = kPacketLanes;
// Where a secondary ray starts along itself, in roundings of the larger of |p| and the
// radius of the sphere it leaves (the scale of the terms Embree's float sphere test forms,
// so of its error there): beyond that error, and short of any other sphere but where two
// nearly touch.
constexpr float kSelfOffset = 128 * std::numeric_limits<float>::epsilon();

// A packet's paths: their current rays, the surfaces those hit, the light being shaded,
// and what each path has gathered. Structure of arrays, so each step is one SIMD loop.
struct alignas(64) PathPacket {
    RTCRayHit16 rays;
    RTCRay16 shadow;
    int valid[kLanes];        // lanes whose current ray is traced
    int shadow_valid[kLanes]; // lanes the current light adds something to
    float px[kLanes], py[kLanes], pz[kLanes], nx[kLanes], ny[kLanes], nz[kLanes];
    float vx[kLanes], vy[kLanes], vz[kLanes]; // unit, back along the ray
    float cr[kLanes], cg[kLanes], cb[kLanes], ka[kLanes], kd[kLanes], ks[kLanes], ksp[kLanes],
        ksm[kLanes], kr[3][kLanes], offset[kLanes];
    float lambert[kLanes], spec[kLanes]; // the current light's two factors
    float weight[3][kLanes], colour[3][kLanes];
};

int validLanes(const int* valid)
{
    int n = 0;
    for (int l = 0; l < kLanes; ++l)
        n += valid[l] == kLaneValid;
    return n;
}

void startPaths(PathPacket& p)
{
    for (int a = 0; a < 3; ++a)
        for (int l = 0; l < kLanes; ++l) {
            p.weight[a][l] = 1.0f;
            p.colour[a][l] = 0.0f;
        }
}

// What each traced lane's ray hit: a lane that hit nothing adds its weight of background
// and stops; one that hit a sphere takes its surface and material and adds the ambient term.
void hitSurfaces(const FlatCamera& c, const FlatSphere* spheres, PathPacket& p)
{
    const RTCRay16& r = p.rays.ray;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const bool traced = p.valid[l] == kLaneValid;
        const bool hit = traced && p.rays.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
        p.valid[l] = hit ? kLaneValid : kLaneInvalid;
        const FlatSphere& s = spheres[hit ? p.rays.hit.primID[l] : 0];
        takeSurface(r, l, hit ? r.tfar[l] : 0.0f, s, p);
        p.kr[0][l] = s.krr;
        p.kr[1][l] = s.krg;
        p.kr[2][l] = s.krb;
        p.offset[l] = kSelfOffset * std::max(std::max(std::fabs(p.px[l]), std::fabs(p.py[l])),
                                             std::max(std::fabs(p.pz[l]), s.r));
        const float escaped = traced && !hit ? 1.0f : 0.0f, lit = hit ? 1.0f : 0.0f;
        p.colour[0][l] +=
            p.weight[0][l] * (escaped * c.background[0] + lit * s.ka * s.cr * c.ambient[0]);
        p.colour[1][l] +=
            p.weight[1][l] * (escaped * c.background[1] + lit * s.ka * s.cg * c.ambient[1]);
        p.colour[2][l] +=
            p.weight[2][l] * (escaped * c.background[2] + lit * s.ka * s.cb * c.ambient[2]);
    }
}

// One light's Lambert and highlight factors at each traced lane's hit, which lanes it adds
// something to, and where it casts shadows, their shadow rays towards it.
void prepareLight(const FlatLight& light, bool is_point, PathPacket& p)
{
    RTCRay16& s = p.shadow;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        float lx = light.x, ly = light.y, lz = light.z, distance = INFINITY;
        if (is_point) {
            lx -= p.px[l];
            ly -= p.py[l];
            lz -= p.pz[l];
            distance = std::sqrt(lx * lx + ly * ly + lz * lz);
            const float inv = 1.0f / distance;
            lx *= inv;
            ly *= inv;
            lz *= inv;
        }
        const LightFactors f = lightFactors(lx, ly, lz, p.vx[l], p.vy[l], p.vz[l], l, p);
        p.lambert[l] = f.lambert;
        p.spec[l] = f.spec;
        const bool adds = p.valid[l] == kLaneValid && (p.lambert[l] > 0.0f || p.spec[l] > 0.0f);
        p.shadow_valid[l] = adds ? kLaneValid : kLaneInvalid;
        s.org_x[l] = p.px[l];
        s.org_y[l] = p.py[l];
        s.org_z[l] = p.pz[l];
        s.dir_x[l] = lx;
        s.dir_y[l] = ly;
        s.dir_z[l] = lz;
        s.tnear[l] = p.offset[l];
        s.tfar[l] = distance;
        s.time[l] = 0.0f;
        s.mask[l] = ~0u;
        s.id[l] = unsigned(l);
        s.flags[l] = 0;
    }
}

// Adds the light's diffuse and highlight to each lane it reaches: rtcOccluded sets tfar to
// -infinity where the shadow ray is blocked.
void addLight(const FlatLight& light, PathPacket& p)
{
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const bool blocked =
            light.shadows && p.shadow_valid[l] == kLaneValid && p.shadow.tfar[l] == -INFINITY;
        const float reach = p.shadow_valid[l] == kLaneValid && !blocked ? 1.0f : 0.0f;
        const float white = 1.0f - p.ksm[l];
        const float d = reach * p.kd[l] * p.lambert[l], s = reach * p.ks[l] * p.spec[l];
        p.colour[0][l] +=
            p.weight[0][l] * light.r * (d * p.cr[l] + s * (p.ksm[l] * p.cr[l] + white));
        p.colour[1][l] +=
            p.weight[1][l] * light.g * (d * p.cg[l] + s * (p.ksm[l] * p.cg[l] + white));
        p.colour[2][l] +=
            p.weight[2][l] * light.b * (d * p.cb[l] + s * (p.ksm[l] * p.cb[l] + white));
    }
}

// The lanes whose hit reflects go on along the mirror direction, their weight times kr.
void reflectRays(PathPacket& p)
{
    RTCRay16& r = p.rays.ray;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const bool mirror = p.kr[0][l] != 0.0f || p.kr[1][l] != 0.0f || p.kr[2][l] != 0.0f;
        p.valid[l] = p.valid[l] == kLaneValid && mirror ? kLaneValid : kLaneInvalid;
        for (int a = 0; a < 3; ++a)
            p.weight[a][l] *= p.kr[a][l];
        // d = -v; d - 2 (d.n) n = -v + 2 (v.n) n
        const float twice = 2.0f * (p.vx[l] * p.nx[l] + p.vy[l] * p.ny[l] + p.vz[l] * p.nz[l]);
        r.org_x[l] = p.px[l];
        r.org_y[l] = p.py[l];
        r.org_z[l] = p.pz[l];
        r.dir_x[l] = twice * p.nx[l] - p.vx[l];
        r.dir_y[l] = twice * p.ny[l] - p.vy[l];
        r.dir_z[l] = twice * p.nz[l] - p.vz[l];
        r.tnear[l] = p.offset[l];
        r.tfar[l] = INFINITY;
        p.rays.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
    }
}

void copyRay(const RTCRay16& from, int l, RTCRay& to)
{
    to.org_x = from.org_x[l];
    to.org_y = from.org_y[l];
    to.org_z = from.org_z[l];
    to.dir_x = from.dir_x[l];
    to.dir_y = from.dir_y[l];
    to.dir_z = from.dir_z[l];
    to.tnear = from.tnear[l];
    to.tfar = from.tfar[l];
    to.time = 0.0f;
    to.mask = ~0u;
    to.id = unsigned(l);
    to.flags = 0;
}

void intersect(EmbreeSecondary mode, RTCScene scene, RTCIntersectContext& context, PathPacket& p)
{
    if (mode == EmbreeSecondary::Packets) {
        rtcIntersect16(p.valid, scene, &context, &p.rays);
        return;
    }
    for (int l = 0; l < kLanes; ++l) {
        if (p.valid[l] != kLaneValid)
            continue;
        RTCRayHit one;
        copyRay(p.rays.ray, l, one.ray);
        one.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &one);
        p.rays.ray.tfar[l] = one.ray.tfar;
        p.rays.hit.geomID[l] = one.hit.geomID;
        p.rays.hit.primID[l] = one.hit.primID;
    }
}

void occluded(EmbreeSecondary mode, RTCScene scene, RTCIntersectContext& context, PathPacket& p)
{
    if (mode == EmbreeSecondary::Packets) {
        rtcOccluded16(p.shadow_valid, scene, &context, &p.shadow);
        return;
    }
    for (int l = 0; l < kLanes; ++l) {
        if (p.shadow_valid[l] != kLaneValid)
            continue;
        RTCRay one;
        copyRay(p.shadow, l, one);
        rtcOccluded1(scene, &context, &one);
        p.shadow.tfar[l] = one.tfar;
    }
}

void packetColours(const PathPacket& p, std::uint32_t* out)
{
#pragma omp simd
    for (int l = 0; l < kLanes; ++l)
        out[l] = packedColor(p.colour[0][l], p.colour[1][l], p.colour[2][l]);
}

} // namespace

EmbreeTracer::EmbreeTracer(const Scene& scene, EmbreeSecondary secondary)
    : spheres_(scene), flat_(flatScene(scene)), secondary_(secondary)
{
}

EmbreeRayCounts EmbreeTracer::render(int width, int height, Image& out) const
{
    if (out.width != width || out.height != height)
        out = Image(width, height);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.rgba.data());
    const int columns = (width + kPacketSide - 1) / kPacketSide;
    const int rows = (height + kPacketSide - 1) / kPacketSide;
    const long packets = long(columns) * rows;
    const RTCScene scene = spheres_.scene();
    long eye = 0, shadow = 0, reflected = 0;
#pragma omp parallel reduction(+ : eye, shadow, reflected)
    {
        PathPacket p;
        RTCIntersectContext coherent, incoherent;
        rtcInitIntersectContext(&coherent);
        coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcInitIntersectContext(&incoherent);
        incoherent.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        std::uint32_t colours[kLanes];
#pragma omp for schedule(dynamic, 64)
        for (long k = 0; k < packets; ++k) {
            const int i0 = int(k % columns) * kPacketSide, j0 = int(k / columns) * kPacketSide;
            eyeRays16(flat_.camera, i0, j0, width, height, p.rays, p.valid);
            eye += validLanes(p.valid);
            rtcIntersect16(p.valid, scene, &coherent, &p.rays);
            startPaths(p);
            for (int depth = 0;; ++depth) {
                hitSurfaces(flat_.camera, flat_.spheres.data(), p);
                if (validLanes(p.valid) == 0)
                    break;
                for (const FlatLight& light : flat_.directional) {
                    prepareLight(light, false, p);
                    if (light.shadows) {
                        shadow += validLanes(p.shadow_valid);
                        occluded(secondary_, scene, incoherent, p);
                    }
                    addLight(light, p);
                }
                for (const FlatLight& light : flat_.point) {
                    prepareLight(light, true, p);
                    if (light.shadows) {
                        shadow += validLanes(p.shadow_valid);
                        occluded(secondary_, scene, incoherent, p);
                    }
                    addLight(light, p);
                }
                if (depth == flat_.max_depth)
                    break;
                reflectRays(p);
                const int going_on = validLanes(p.valid);
                if (going_on == 0)
                    break;
                reflected += going_on;
                intersect(secondary_, scene, incoherent, p);
            }
            packetColours(p, colours);
            storePacket(colours, i0, j0, width, height, pixels);
        }
    }
    return {eye, shadow, reflected};
}

} // namespace rc::bench
