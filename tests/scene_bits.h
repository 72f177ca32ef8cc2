// A scene file's content as bits, to tell two readings of one file apart down to the sign
// of a zero (tests/fast_scene_reader_test.cpp, fuzz/scene_file_fuzzer.cpp).
#pragma once

#include "host/scene/scene_file.h"

#include <bit>
#include <cstdint>
#include <variant>
#include <vector>

namespace rc::test {

inline void appendBits(std::vector<std::uint64_t>& out, double v)
{
    out.push_back(std::bit_cast<std::uint64_t>(v));
}

inline void appendBits(std::vector<std::uint64_t>& out, const Vec3& v)
{
    appendBits(out, v.x);
    appendBits(out, v.y);
    appendBits(out, v.z);
}

// Every number of `file` in a fixed order, with the image size, each light's kind and
// shadow flag, and the depth.
inline std::vector<std::uint64_t> sceneBits(const SceneFile& file)
{
    constexpr std::uint64_t kNoSize = ~std::uint64_t(0);
    std::vector<std::uint64_t> out{file.width ? std::uint64_t(*file.width) : kNoSize,
                                   file.height ? std::uint64_t(*file.height) : kNoSize};
    const Scene& s = file.scene;
    for (const Vec3& v : {s.camera.eye, s.camera.lower_left, s.camera.upper_left,
                          s.camera.lower_right, s.camera.upper_right, s.background})
        appendBits(out, v);
    for (const Sphere& sphere : s.spheres) {
        appendBits(out, sphere.center);
        appendBits(out, sphere.radius);
        appendBits(out, sphere.color);
        const Material& m = sphere.material;
        for (double k : {m.ka, m.kd, m.ks, m.ksp, m.ksm})
            appendBits(out, k);
        appendBits(out, m.kr);
    }
    for (const Light& light : s.lights) {
        out.push_back(light.index());
        std::visit(
            [&out](const auto& l) {
                using Kind = std::decay_t<decltype(l)>;
                if constexpr (std::is_same_v<Kind, DirectionalLight>)
                    appendBits(out, l.direction);
                if constexpr (std::is_same_v<Kind, PointLight>)
                    appendBits(out, l.position);
                if constexpr (!std::is_same_v<Kind, AmbientLight>)
                    out.push_back(l.shadows);
                appendBits(out, l.color);
            },
            light);
    }
    out.push_back(std::uint64_t(s.max_depth));
    return out;
}

} // namespace rc::test
