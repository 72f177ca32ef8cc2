#include "host/render/launch_tuning.h"

#include "host/render/frame_timer.h"
#include "host/render/launch_cache.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rc {

namespace {

constexpr unsigned kCandidates[] = {1, 2, 4, 8, 16};

// `width` x `height` scaled by one factor so that it holds at most kMaxTuningPixels.
std::pair<int, int> tuningSize(int width, int height)
{
    const double pixels = double(width) * height;
    if (pixels <= double(kMaxTuningPixels))
        return {width, height};
    const double scale = std::sqrt(double(kMaxTuningPixels) / pixels);
    return {std::max(1, int(width * scale)), std::max(1, int(height * scale))};
}

double medianFrameMs(Renderer& renderer, int width, int height)
{
    Image image;
    renderer.render(width, height, image); // the first launch compiles on some drivers
    FrameTimes times;
    for (int i = 0; i < kTuningFrames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(width, height, image);
        times.add(std::chrono::steady_clock::now() - start);
    }
    return times.medianMilliseconds();
}

// The fastest count, or `guess` where it is within kTuningMargin of the fastest.
unsigned chooseLanes(const std::vector<LaneTiming>& timings, unsigned guess)
{
    const auto fastest = std::min_element(
        timings.begin(), timings.end(),
        [](const LaneTiming& a, const LaneTiming& b) { return a.median_ms < b.median_ms; });
    for (const LaneTiming& t : timings)
        if (t.lanes == guess && t.median_ms <= fastest->median_ms * (1 + kTuningMargin))
            return guess;
    return fastest->lanes;
}

} // namespace

LaneTuning tuneLanes(const cl::Device& device, const Scene& scene, int width, int height,
                     const RendererOptions& options)
{
    const auto start = std::chrono::steady_clock::now();
    const auto [w, h] = tuningSize(width, height);
    LaneTuning tuning;
    ProgramConfig config;
    for (const unsigned lanes : kCandidates) {
        RendererOptions candidate = options;
        candidate.lanes = lanes;
        Renderer renderer(device, scene, candidate);
        config = renderer.config();
        tuning.timings.push_back({lanes, medianFrameMs(renderer, w, h)});
    }
    tuning.guess = startingLaneGuess(device, config.arithmetic);
    tuning.fastest = chooseLanes(tuning.timings, tuning.guess);
    tuning.stored = LaunchCache(options.cache_folder)
                        .store(LaunchCache::keyFor(device, config), tuning.fastest);
    tuning.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return tuning;
}

} // namespace rc
