// Choosing the launch shape by measurement: every supported lane count is timed on the real
// kernel, with the scene and (at most kMaxTuningPixels of) the image size it will render, then
// a few work-group shapes at the fastest count, and the choice is kept in the launch cache,
// where every later Renderer with lanes 0 finds it. The widths a device reports are only the
// starting guess: Intel's CPU runtime and rusticl report 1 and are far slower there than
// at 16, and rusticl's own work-group choice can beat the fixed 8x1 (docs/experiments.md).
#pragma once

#include "host/render/launch_shape.h"
#include "host/render/renderer.h"

#include <functional>
#include <vector>

namespace rc {

// The real size up to 4K: which count wins depends on it (docs/performance.md, *OpenCL
// implementations*).
inline constexpr long kMaxTuningPixels = 3840L * 2160L;
inline constexpr int kTuningFrames = 5; // timed, after one untimed frame per candidate
// The default is kept unless another candidate is faster by more than this share: a shared
// machine's noise alone must not move the choice.
inline constexpr double kTuningMargin = 0.05;
// A frame timed across a pause (TuningPauses) is timed again, up to this many times per
// candidate; past that the tuning gives up and keeps nothing.
inline constexpr int kMaxRetimedFrames = 200;

// How many times the tuning has been paused so far (the viewer stops a background tuning
// while it renders its own frames). Empty: never paused.
using TuningPauses = std::function<unsigned()>;

struct LaunchTiming {
    LaunchShape shape;  // shape.group: none for the renderer's default
    double best_ms = 0; // the fastest of its kTuningFrames frames
};

struct LaunchTuning {
    std::vector<LaunchTiming> lane_timings;  // default shape, fewest lanes first
    std::vector<LaunchTiming> group_timings; // at the chosen lanes, the default shape first
    unsigned guess = 0;                      // startingLaneGuess()
    LaunchShape chosen;                      // the defaults unless beaten by kTuningMargin
    bool completed = false;   // false: chosen and stored unset, for one of these reasons:
    bool nothing_ran = false; // no candidate of a stage built and ran, or else it gave up
                              // after kMaxRetimedFrames
    bool stored = false;      // kept in the launch cache
    int retimed_frames = 0;   // frames timed again after a pause
    double seconds = 0;       // the whole tuning: builds (or cache loads) and frames
};

// The shapes tried at `lanes` besides the default, before the device's limits.
std::vector<GroupShape> groupCandidates(unsigned lanes);

// Times each lane count for `scene` at `width` x `height` (scaled down, keeping its shape,
// to at most kMaxTuningPixels) with `options` (its lanes and group ignored), then the group
// candidates at the fastest count, and stores the choice.
LaunchTuning tuneLaunch(const cl::Device& device, const Scene& scene, int width, int height,
                        const RendererOptions& options, const TuningPauses& pauses = {});

} // namespace rc
