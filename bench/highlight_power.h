// max(r.v, 0)^ksp in float, vectorisable: log2 and exp2 by the same series as
// kernels/power.cl and bench/openmp_baseline.cpp (libm's powf is not vectorised without
// -ffast-math), inline so the loops that call it stay SIMD. ksp = 0 gives 1, as docs/spec.md
// asks.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace rc::bench {

[[gnu::always_inline]] inline float seriesLog2(float x)
{
    constexpr float kSqrt2 = 1.41421356f, kTwoOverLn2 = 2.88539008f;
    constexpr int kExponentBias = 127, kMantissaBits = 23;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    int e = int(bits >> kMantissaBits) - kExponentBias;
    float m = std::bit_cast<float>((bits & 0x007fffffu) | 0x3f800000u); // in [1, 2)
    const bool high = m > kSqrt2;
    m = high ? m * 0.5f : m;
    e += high ? 1 : 0;
    const float s = (m - 1.0f) / (m + 1.0f), s2 = s * s; // log(m) = 2 atanh(s)
    const float series = s * (1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 / 9))));
    return x > 0.0f ? float(e) + kTwoOverLn2 * series : -INFINITY;
}

[[gnu::always_inline]] inline float seriesExp2(float y)
{
    constexpr float kLn2 = 0.693147181f, kMin = -126.0f, kMax = 127.0f;
    constexpr float kRoundingShift = 12582912.0f; // 1.5 * 2^23: adding it rounds to an integer
    constexpr int kExponentBias = 127, kMantissaBits = 23;
    const float c = std::min(std::max(y, kMin), kMax);
    const float n = (c + kRoundingShift) - kRoundingShift;
    const float z = (c - n) * kLn2; // e^z = 2^(c - n), |c - n| <= 1/2
    const float series =
        1.0f +
        z * (1.0f +
             z * (0.5f +
                  z * (1.0f / 6 +
                       z * (1.0f / 24 + z * (1.0f / 120 + z * (1.0f / 720 + z * (1.0f / 5040)))))));
    const float scale =
        std::bit_cast<float>(std::uint32_t(int(n) + kExponentBias) << kMantissaBits);
    return y < kMin ? 0.0f : series * scale;
}

[[gnu::always_inline]] inline float highlightPower(float r_dot_v, float ksp)
{
    const float x = std::max(r_dot_v, 0.0f);
    return ksp == 0.0f ? 1.0f : seriesExp2(ksp * seriesLog2(x));
}

} // namespace rc::bench
