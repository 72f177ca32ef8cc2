// Choosing the lane count by measurement: every supported count is timed on the real
// kernel, with the scene and (at most kMaxTuningPixels of) the image size it will render,
// and the fastest is kept in the launch cache, where every later Renderer with lanes 0
// finds it. The widths a device reports are only the starting guess: Intel's CPU runtime
// and rusticl report 1 and are 4-7x slower there than at 16.
#pragma once

#include "host/render/renderer.h"

#include <vector>

namespace rc {

// The real size up to 4K: which count wins depends on it (PoCL: 8 lanes at 1 MP, 16 at 4K).
inline constexpr long kMaxTuningPixels = 3840L * 2160L;
inline constexpr int kTuningFrames = 5; // timed, after one untimed frame per candidate
// The guess is kept unless another count is faster by more than this share: a shared
// machine's noise alone must not move the choice.
inline constexpr double kTuningMargin = 0.05;

struct LaneTiming {
    unsigned lanes = 0;
    double median_ms = 0;
};

struct LaneTuning {
    std::vector<LaneTiming> timings; // every candidate, fewest lanes first
    unsigned guess = 0;              // startingLaneGuess()
    unsigned fastest = 0;            // the chosen count: the guess unless beaten by kTuningMargin
    bool stored = false;             // kept in the launch cache
    double seconds = 0;              // the whole tuning: builds (or cache loads) and frames
};

// Times each lane count for `scene` at `width` x `height` (scaled down, keeping its shape,
// to at most kMaxTuningPixels) with `options` (its lanes ignored) and stores the fastest.
LaneTuning tuneLanes(const cl::Device& device, const Scene& scene, int width, int height,
                     const RendererOptions& options);

} // namespace rc
