// What the traced-frame benchmarks share (raytrace_bench, whitted_bench): rays per second by
// kind as counters, a renderer's frames timed with their rays counted in one frame more,
// untimed (the counts' atomics slow the frame: docs/experiments.md), and a drag on sphere 1.
#pragma once

#include "bench/frame_size.h"
#include "host/image/image.h"
#include "host/render/renderer.h"

#include <benchmark/benchmark.h>

namespace rc::bench {

inline void reportRayRates(benchmark::State& state, double eye, double shadow, double reflected)
{
    const auto rate = [](double count) {
        return benchmark::Counter(count * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    };
    state.counters["eye_Mrays_per_s"] = rate(eye);
    state.counters["shadow_Mrays_per_s"] = rate(shadow);
    state.counters["reflected_Mrays_per_s"] = rate(reflected);
    state.counters["all_Mrays_per_s"] = rate(eye + shadow + reflected);
}

// Times `renderer`'s frames of `size`, then renders one more into `image` with its rays
// counted and reports their rates (an untraced program counts none: a ray per pixel).
inline void timeCountedFrames(benchmark::State& state, Renderer& renderer, FrameSize size,
                              Image& image)
{
    renderer.render(size.width, size.height, image); // warm-up: allocation, first run
    for (auto _ : state) {
        renderer.render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    renderer.countRays(true);
    renderer.render(size.width, size.height, image);
    const RayCounts rays = renderer.rayCounts();
    renderer.countRays(false);
    const double eye =
        renderer.config().traced ? double(rays.eye) : double(size.width) * size.height;
    reportRayRates(state, eye, double(rays.shadow), double(rays.reflected));
}

// A drag on sphere 1 (Renderer::renderChanges), alternating two materials.
inline void timeDrag(benchmark::State& state, Renderer& renderer, FrameSize size)
{
    constexpr double kKsmA = 0.3, kKsmB = 0.7, kKspA = 40, kKspB = 200;
    Image image;
    renderer.render(size.width, size.height, image);
    bool flip = false;
    for (auto _ : state) {
        flip = !flip;
        renderer.setEditedSphereMaterial(flip ? kKsmA : kKsmB, flip ? kKspA : kKspB);
        renderer.renderChanges(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
}

} // namespace rc::bench
