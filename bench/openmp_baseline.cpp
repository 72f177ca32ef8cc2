#include "bench/openmp_baseline.h"

#include "bench/light_terms.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace rc::bench {

namespace {

using FlatSphere = OpenMpBaseline::FlatSphere;
using FlatLight = OpenMpBaseline::FlatLight;
using FlatCamera = OpenMpBaseline::FlatCamera;

constexpr float kChannelMax = 255.0f;
constexpr std::uint32_t kOpaque = 0xff000000u;

void store(float* out, Vec3 v)
{
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}

[[gnu::always_inline]] inline std::uint32_t toByte(float v)
{
    return std::uint32_t(std::min(std::max(v, 0.0f), 1.0f) * kChannelMax + 0.5f);
}

// The pixel loop is strip-mined: each thread takes rows, each row is walked in blocks of
// kBlock pixels, and every step of the model is one short `omp simd` loop over the block.
// Workaround (GCC 12): written as one loop body per pixel, it vectorises none of it (it
// folds the comparisons of a selected root into a select of masks that it cannot vectorise;
// docs/experiments.md); one operation per loop it vectorises every one.
constexpr int kBlock = 16;

struct Block {
    float dx[kBlock], dy[kBlock], dz[kBlock];
    float t[kBlock], nx[kBlock], ny[kBlock], nz[kBlock], px[kBlock], py[kBlock], pz[kBlock];
    int hit[kBlock];
    float cr[kBlock], cg[kBlock], cb[kBlock], ka[kBlock], kd[kBlock], ks[kBlock], ksp[kBlock],
        ksm[kBlock];
    float diff[3][kBlock], spec[3][kBlock];
};

void blockRays(const FlatCamera& cam, int i0, float inv_w, float v, Block& b)
{
    const float rx = cam.p00[0] + v * cam.pv[0] - cam.eye[0];
    const float ry = cam.p00[1] + v * cam.pv[1] - cam.eye[1];
    const float rz = cam.p00[2] + v * cam.pv[2] - cam.eye[2];
#pragma omp simd
    for (int l = 0; l < kBlock; ++l) {
        const float u = (float(i0 + l) + 0.5f) * inv_w;
        const float x = rx + u * cam.pu[0], y = ry + u * cam.pu[1], z = rz + u * cam.pu[2];
        const float inv = 1.0f / std::sqrt(x * x + y * y + z * z);
        b.dx[l] = x * inv;
        b.dy[l] = y * inv;
        b.dz[l] = z * inv;
        b.t[l] = INFINITY;
        b.hit[l] = -1;
    }
}

void blockSphere(const FlatCamera& cam, const FlatSphere& s, int k, Block& b)
{
    const float fx = cam.eye[0] - s.cx, fy = cam.eye[1] - s.cy, fz = cam.eye[2] - s.cz;
    const float c = fx * fx + fy * fy + fz * fz - s.r2;
    const bool outside = c > 0.0f; // the same for every pixel
    float t[kBlock], hx[kBlock], hy[kBlock], hz[kBlock];
#pragma omp simd
    for (int l = 0; l < kBlock; ++l) {
        const float bb = -(fx * b.dx[l] + fy * b.dy[l] + fz * b.dz[l]);
        const float lx = fx + bb * b.dx[l], ly = fy + bb * b.dy[l], lz = fz + bb * b.dz[l];
        const float disc = s.r2 - (lx * lx + ly * ly + lz * lz);
        const float root = std::sqrt(std::max(disc, 0.0f));
        // outside: the near root c / (b + root), stable; inside: the far root b + root
        const float root_t = outside ? c / (bb + root) : bb + root;
        t[l] = disc >= 0.0f ? root_t : -1.0f; // a miss: behind the eye
        const float along = outside ? -root : root;
        hx[l] = lx + along * b.dx[l];
        hy[l] = ly + along * b.dy[l];
        hz[l] = lz + along * b.dz[l];
    }
#pragma omp simd
    for (int l = 0; l < kBlock; ++l) {
        const bool nearer = (t[l] > 0.0f) & (t[l] < b.t[l]);
        b.t[l] = nearer ? t[l] : b.t[l];
        b.hit[l] = nearer ? k : b.hit[l];
        b.nx[l] = nearer ? hx[l] * s.inv_r : b.nx[l];
        b.ny[l] = nearer ? hy[l] * s.inv_r : b.ny[l];
        b.nz[l] = nearer ? hz[l] * s.inv_r : b.nz[l];
        b.px[l] = nearer ? s.cx + hx[l] : b.px[l];
        b.py[l] = nearer ? s.cy + hy[l] : b.py[l];
        b.pz[l] = nearer ? s.cz + hz[l] : b.pz[l];
    }
}

void blockMaterial(const FlatSphere* spheres, int count, Block& b)
{
#pragma omp simd
    for (int l = 0; l < kBlock; ++l) {
        b.cr[l] = b.cg[l] = b.cb[l] = b.ka[l] = b.kd[l] = b.ks[l] = b.ksp[l] = b.ksm[l] = 0.0f;
        for (int c = 0; c < 3; ++c)
            b.diff[c][l] = b.spec[c][l] = 0.0f;
    }
    for (int k = 0; k < count; ++k) {
        const FlatSphere s = spheres[k];
#pragma omp simd
        for (int l = 0; l < kBlock; ++l) {
            const bool here = b.hit[l] == k;
            b.cr[l] = here ? s.cr : b.cr[l];
            b.cg[l] = here ? s.cg : b.cg[l];
            b.cb[l] = here ? s.cb : b.cb[l];
            b.ka[l] = here ? s.ka : b.ka[l];
            b.kd[l] = here ? s.kd : b.kd[l];
            b.ks[l] = here ? s.ks : b.ks[l];
            b.ksp[l] = here ? s.ksp : b.ksp[l];
            b.ksm[l] = here ? s.ksm : b.ksm[l];
        }
    }
}

// The terms of one light whose unit vector towards it is (lx, ly, lz), for lane l.
[[gnu::always_inline]] inline void addLight(const FlatLight& light, float lx, float ly, float lz,
                                            int l, Block& b)
{
    addLightTerms(light, lx, ly, lz, -b.dx[l], -b.dy[l], -b.dz[l], l, b);
}

void blockDirectional(const FlatLight& light, Block& b)
{
#pragma omp simd
    for (int l = 0; l < kBlock; ++l)
        addLight(light, light.x, light.y, light.z, l, b);
}

void blockPoint(const FlatLight& light, Block& b)
{
#pragma omp simd
    for (int l = 0; l < kBlock; ++l) {
        const float lx = light.x - b.px[l], ly = light.y - b.py[l], lz = light.z - b.pz[l];
        const float inv = 1.0f / std::sqrt(lx * lx + ly * ly + lz * lz);
        addLight(light, lx * inv, ly * inv, lz * inv, l, b);
    }
}

void blockStore(const FlatCamera& cam, const Block& b, int count, std::uint32_t* out)
{
#pragma omp simd
    for (int l = 0; l < count; ++l) {
        const float white = 1.0f - b.ksm[l];
        const float r = b.cr[l] * (b.ka[l] * cam.ambient[0] + b.kd[l] * b.diff[0][l]) +
                        b.ks[l] * (b.ksm[l] * b.cr[l] + white) * b.spec[0][l];
        const float g = b.cg[l] * (b.ka[l] * cam.ambient[1] + b.kd[l] * b.diff[1][l]) +
                        b.ks[l] * (b.ksm[l] * b.cg[l] + white) * b.spec[1][l];
        const float bl = b.cb[l] * (b.ka[l] * cam.ambient[2] + b.kd[l] * b.diff[2][l]) +
                         b.ks[l] * (b.ksm[l] * b.cb[l] + white) * b.spec[2][l];
        const std::uint32_t lit = toByte(r) | toByte(g) << 8 | toByte(bl) << 16;
        out[l] = kOpaque | (b.hit[l] >= 0 ? lit : 0u); // background: black, as in AS4
    }
}

} // namespace

void OpenMpBaseline::render(int width, int height, Image& out) const
{
    if (out.width != width || out.height != height)
        out = Image(width, height);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.rgba.data());
    const float inv_w = 1.0f / float(width), inv_h = 1.0f / float(height);
    const int sphere_count = int(spheres_.size());
#pragma omp parallel for schedule(static)
    for (int j = 0; j < height; ++j) {
        const float v = (float(j) + 0.5f) * inv_h;
        Block b;
        for (int i0 = 0; i0 < width; i0 += kBlock) {
            blockRays(camera_, i0, inv_w, v, b);
            for (int k = 0; k < sphere_count; ++k)
                blockSphere(camera_, spheres_[k], k, b);
            blockMaterial(spheres_.data(), sphere_count, b);
            for (const FlatLight& l : directional_)
                blockDirectional(l, b);
            for (const FlatLight& l : point_)
                blockPoint(l, b);
            const int count = std::min(kBlock, width - i0);
            blockStore(camera_, b, count, pixels + std::size_t(j) * width + i0);
        }
    }
}

OpenMpBaseline::OpenMpBaseline(const Scene& scene)
{
    const Camera& c = scene.camera;
    store(camera_.eye, c.eye);
    store(camera_.p00, c.lower_left);
    store(camera_.pu, c.lower_right - c.lower_left);
    store(camera_.pv, c.upper_left - c.lower_left);
    Rgb ambient;
    for (const auto& a : lightsOf<AmbientLight>(scene))
        ambient = ambient + a.color;
    store(camera_.ambient, ambient);
    for (const auto& s : scene.spheres)
        spheres_.push_back({float(s.center.x), float(s.center.y), float(s.center.z),
                            float(s.radius * s.radius), float(1 / s.radius), float(s.color.x),
                            float(s.color.y), float(s.color.z), float(s.material.ka),
                            float(s.material.kd), float(s.material.ks), float(s.material.ksp),
                            float(s.material.ksm)});
    for (const auto& l : lightsOf<DirectionalLight>(scene)) {
        const Vec3 toward = -normalize(l.direction);
        directional_.push_back({float(toward.x), float(toward.y), float(toward.z), float(l.color.x),
                                float(l.color.y), float(l.color.z)});
    }
    for (const auto& l : lightsOf<PointLight>(scene))
        point_.push_back({float(l.position.x), float(l.position.y), float(l.position.z),
                          float(l.color.x), float(l.color.y), float(l.color.z)});
}

} // namespace rc::bench
