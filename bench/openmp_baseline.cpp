#include "bench/openmp_baseline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rc::bench {

namespace {

void store(float* out, Vec3 v)
{
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}

constexpr float kChannelMax = 255.0f;

inline std::uint32_t toByte(float v)
{
    return std::uint32_t(std::min(std::max(v, 0.0f), 1.0f) * kChannelMax + 0.5f);
}

} // namespace

OpenMpBaseline::OpenMpBaseline(const Scene& scene)
{
    const Camera& c = scene.camera;
    store(eye_, c.eye);
    store(p00_, c.lower_left);
    store(pu_, c.lower_right - c.lower_left);
    store(pv_, c.upper_left - c.lower_left);
    Rgb ambient;
    for (const auto& a : lightsOf<AmbientLight>(scene))
        ambient = ambient + a.color;
    store(ambient_, ambient);
    for (const auto& s : scene.spheres)
        spheres_.push_back({float(s.center.x), float(s.center.y), float(s.center.z),
                            float(s.radius * s.radius), float(1 / s.radius), float(s.color.x),
                            float(s.color.y), float(s.color.z), float(s.material.ka),
                            float(s.material.kd), float(s.material.ks), float(s.material.ksp),
                            float(s.material.ksm)});
    for (const auto& l : lightsOf<DirectionalLight>(scene)) {
        const Vec3 toward = -normalize(l.direction);
        directional_.push_back({float(toward.x), float(toward.y), float(toward.z),
                                float(l.color.x), float(l.color.y), float(l.color.z)});
    }
    for (const auto& l : lightsOf<PointLight>(scene))
        point_.push_back({float(l.position.x), float(l.position.y), float(l.position.z),
                          float(l.color.x), float(l.color.y), float(l.color.z)});
}

void OpenMpBaseline::render(int width, int height, Image& out) const
{
    if (out.width != width || out.height != height)
        out = Image(width, height);
    auto* pixels = reinterpret_cast<std::uint32_t*>(out.rgba.data());
    const FlatSphere* spheres = spheres_.data();
    const int sphere_count = int(spheres_.size());
    const FlatLight* dirs = directional_.data();
    const int dir_count = int(directional_.size());
    const FlatLight* points = point_.data();
    const int point_count = int(point_.size());
    const float ex = eye_[0], ey = eye_[1], ez = eye_[2];
    const long total = long(width) * height;

#pragma omp parallel for simd schedule(static)
    for (long p = 0; p < total; ++p) {
        const int i = int(p % width), j = int(p / width);
        const float u = (float(i) + 0.5f) / float(width);
        const float v = (float(j) + 0.5f) / float(height);
        float dx = p00_[0] + u * pu_[0] + v * pv_[0] - ex;
        float dy = p00_[1] + u * pu_[1] + v * pv_[1] - ey;
        float dz = p00_[2] + u * pu_[2] + v * pv_[2] - ez;
        const float inv_len = 1.0f / std::sqrt(dx * dx + dy * dy + dz * dz);
        dx *= inv_len;
        dy *= inv_len;
        dz *= inv_len;

        float best_t = INFINITY;
        int hit = -1;
        for (int k = 0; k < sphere_count; ++k) {
            const FlatSphere& s = spheres[k];
            const float fx = ex - s.cx, fy = ey - s.cy, fz = ez - s.cz;
            const float b = -(fx * dx + fy * dy + fz * dz);
            const float lx = fx + b * dx, ly = fy + b * dy, lz = fz + b * dz;
            const float disc = s.r2 - (lx * lx + ly * ly + lz * lz);
            const float root = std::sqrt(std::max(disc, 0.0f));
            const float c = fx * fx + fy * fy + fz * fz - s.r2;
            const float t_near = b - root;
            const float t = (c > 0.0f) ? t_near : b + root;
            const bool nearer = disc >= 0.0f && t > 0.0f && t < best_t;
            best_t = nearer ? t : best_t;
            hit = nearer ? k : hit;
        }

        std::uint32_t rgba = 0xff000000u;
        if (hit >= 0) {
            const FlatSphere& s = spheres[hit];
            const float px = ex + best_t * dx, py = ey + best_t * dy, pz = ez + best_t * dz;
            const float nx = (px - s.cx) * s.inv_r, ny = (py - s.cy) * s.inv_r,
                        nz = (pz - s.cz) * s.inv_r;
            const float vx = -dx, vy = -dy, vz = -dz;
            const float n_dot_v = nx * vx + ny * vy + nz * vz;
            float diff_r = 0, diff_g = 0, diff_b = 0, spec_r = 0, spec_g = 0, spec_b = 0;
            auto add = [&](float lx, float ly, float lz, const FlatLight& light) {
                const float l_dot_n = lx * nx + ly * ny + lz * nz;
                const float r_dot_v = 2.0f * l_dot_n * n_dot_v - (lx * vx + ly * vy + lz * vz);
                const float lambert = std::max(l_dot_n, 0.0f);
                const float x = std::max(r_dot_v, 0.0f);
                const float spec = s.ksp == 0.0f ? 1.0f : std::exp2(s.ksp * std::log2(x));
                diff_r += lambert * light.r;
                diff_g += lambert * light.g;
                diff_b += lambert * light.b;
                spec_r += spec * light.r;
                spec_g += spec * light.g;
                spec_b += spec * light.b;
            };
            for (int k = 0; k < dir_count; ++k)
                add(dirs[k].x, dirs[k].y, dirs[k].z, dirs[k]);
            for (int k = 0; k < point_count; ++k) {
                float lx = points[k].x - px, ly = points[k].y - py, lz = points[k].z - pz;
                const float inv = 1.0f / std::sqrt(lx * lx + ly * ly + lz * lz);
                add(lx * inv, ly * inv, lz * inv, points[k]);
            }
            const float white = 1.0f - s.ksm;
            const float r = s.cr * (s.ka * ambient_[0] + s.kd * diff_r) +
                            s.ks * (s.ksm * s.cr + white) * spec_r;
            const float g = s.cg * (s.ka * ambient_[1] + s.kd * diff_g) +
                            s.ks * (s.ksm * s.cg + white) * spec_g;
            const float bl = s.cb * (s.ka * ambient_[2] + s.kd * diff_b) +
                             s.ks * (s.ksm * s.cb + white) * spec_b;
            rgba |= toByte(r) | toByte(g) << 8 | toByte(bl) << 16;
        }
        pixels[p] = rgba;
    }
}

} // namespace rc::bench
