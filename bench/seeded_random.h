// A seeded random source whose numbers are the same on every standard library (the
// distributions of <random> are implementation-defined; the engine is not).
#pragma once

#include "host/scene/vec3.h"

#include <cstdint>
#include <random>

namespace rc::scenes {

class SeededRandom {
public:
    explicit SeededRandom(unsigned seed) : engine_(seed) {}

    // Uniform in [0, 1): the top 53 bits of one 64-bit draw.
    double uniform()
    {
        constexpr int kMantissaBits = 53;
        constexpr double kScale = 1.0 / double(std::uint64_t(1) << kMantissaBits);
        return double(engine_() >> (64 - kMantissaBits)) * kScale;
    }

    double uniform(double low, double high) { return low + (high - low) * uniform(); }

    // Uniform on the unit sphere (z uniform in [-1, 1], angle uniform).
    Vec3 unitVector()
    {
        constexpr double kTwoPi = 6.283185307179586;
        const double z = uniform(-1.0, 1.0);
        const double angle = kTwoPi * uniform();
        const double r = std::sqrt(1.0 - z * z);
        return {r * std::cos(angle), r * std::sin(angle), z};
    }

private:
    std::mt19937_64 engine_;
};

} // namespace rc::scenes
