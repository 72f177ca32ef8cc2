#include "host/render/launch_tuning.h"

#include "host/errors.h"
#include "host/render/frame_timer.h"
#include "host/render/launch_cache.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

namespace rc {

namespace {

using Clock = std::chrono::steady_clock;

constexpr unsigned kLaneCandidates[] = {1, 2, 4, 8, 16};

// `width` x `height` scaled by one factor so that it holds at most kMaxTuningPixels.
std::pair<int, int> tuningSize(int width, int height)
{
    const double pixels = double(width) * height;
    if (pixels <= double(kMaxTuningPixels))
        return {width, height};
    const double scale = std::sqrt(double(kMaxTuningPixels) / pixels);
    return {std::max(1, int(width * scale)), std::max(1, int(height * scale))};
}

// One candidate: its renderer, and the frames timed so far.
struct Candidate {
    LaunchShape shape;
    std::unique_ptr<Renderer> renderer;
    FrameTimes times;
    int retimed = 0; // frames of it timed again after a pause
};

// One tuning run: every candidate of a stage is built and run once, then timed one frame
// each in turn, kTuningFrames rounds, so that a shared machine's drift from one second to
// the next falls on all of them alike. Each is judged by its fastest frame: another
// program's load only ever adds time, so the fastest of five is the one it disturbed
// least (with the median, a tuning beside a busy build can choose a lane count far slower
// than the one it chooses alone: docs/experiments.md). A frame timed across a
// pause is timed again; past kMaxRetimedFrames for one candidate the run gives up. A
// candidate the device cannot build or run (out of resources for its group, say) is left
// out. All of a stage's renderers are alive at once: at 4K, 33 MB of pixels each, and
// their tile lists.
class Tuner {
public:
    Tuner(const cl::Device& device, const Scene& scene, int width, int height,
          const RendererOptions& options, const TuningPauses& pauses, LaunchTuning& result)
        : device_(device), scene_(scene), size_(tuningSize(width, height)), options_(options),
          pauses_(pauses), result_(result)
    {
    }

    // The timings of those of `shapes` the kernel takes (a renderer that launched another
    // group than asked is left out), in their order; false where it gave up.
    bool time(const std::vector<LaunchShape>& shapes, std::vector<LaunchTiming>& timings)
    {
        std::vector<Candidate> candidates;
        for (const LaunchShape& shape : shapes)
            if (auto renderer = startedRenderer(shape))
                candidates.push_back({shape, std::move(renderer), {}});
        for (int round = 0; round < kTuningFrames; ++round)
            for (Candidate& c : candidates)
                if (!timeFrame(c))
                    return false;
        for (const Candidate& c : candidates)
            timings.push_back({c.shape, c.times.percentileMilliseconds(0)}); // the fastest
        return true;
    }

    const ProgramConfig& config() const { return config_; }

private:
    std::unique_ptr<Renderer> startedRenderer(const LaunchShape& shape)
    {
        RendererOptions options = options_;
        options.lanes = shape.lanes;
        options.group = shape.group;
        try {
            auto renderer = std::make_unique<Renderer>(device_, scene_, options);
            config_ = renderer->config();
            // the first launch compiles on some drivers
            renderer->render(size_.first, size_.second, image_);
            if (shape.group && renderer->launchedGroup() != *shape.group)
                return nullptr;
            return renderer;
        } catch (const cl::Error&) { // this count or shape only (out of resources, say)
            return nullptr;
        } catch (const RuntimeFailure&) { // its program did not build
            return nullptr;
        }
    }

    bool timeFrame(Candidate& c)
    {
        while (c.retimed <= kMaxRetimedFrames) {
            const unsigned before = pausesSoFar();
            const Clock::time_point start = Clock::now();
            c.renderer->render(size_.first, size_.second, image_);
            const Clock::duration took = Clock::now() - start;
            if (pausesSoFar() == before) {
                c.times.add(took);
                return true;
            }
            ++c.retimed;
            ++result_.retimed_frames;
        }
        return false;
    }

    unsigned pausesSoFar() const { return pauses_ ? pauses_() : 0; }

    cl::Device device_;
    const Scene& scene_;
    std::pair<int, int> size_;
    const RendererOptions& options_;
    const TuningPauses& pauses_;
    LaunchTuning& result_;
    ProgramConfig config_;
    Image image_;
};

// The fastest timing, or `preferred` where it is within kTuningMargin of it.
const LaunchTiming& choose(const std::vector<LaunchTiming>& timings, const LaunchShape& preferred)
{
    const auto fastest = std::min_element(
        timings.begin(), timings.end(),
        [](const LaunchTiming& a, const LaunchTiming& b) { return a.best_ms < b.best_ms; });
    for (const LaunchTiming& t : timings)
        if (t.shape == preferred && t.best_ms <= fastest->best_ms * (1 + kTuningMargin))
            return t;
    return *fastest;
}

} // namespace

std::vector<GroupShape> groupCandidates(unsigned lanes)
{
    // Work-items of `lanes` pixels in a row: wider rows, two rows, squarer. Not the driver's
    // choice: PoCL compiles its work-group function again for every new global size
    // (docs/experiments.md), which a tuning at one size cannot see and a resizing window would
    // pay at each.
    if (lanes > 1)
        return {{16, 1}, {32, 1}, {8, 2}, {4, 4}};
    return {{8, 8}, {16, 16}, {32, 4}, {32, 8}, {64, 4}, kDriversGroup};
}

LaunchTuning tuneLaunch(const cl::Device& device, const Scene& scene, int width, int height,
                        const RendererOptions& options, const TuningPauses& pauses)
{
    const Clock::time_point start = Clock::now();
    LaunchTuning tuning;
    Tuner tuner(device, scene, width, height, options, pauses, tuning);
    std::vector<LaunchShape> lane_shapes;
    for (const unsigned lanes : kLaneCandidates)
        lane_shapes.push_back({lanes, std::nullopt});
    const bool lanes_timed = tuner.time(lane_shapes, tuning.lane_timings);
    tuning.nothing_ran = lanes_timed && tuning.lane_timings.empty();
    tuning.completed = lanes_timed && !tuning.nothing_ran;
    if (tuning.completed) {
        tuning.guess = startingLaneGuess(device, tuner.config().arithmetic);
        const LaunchShape lanes = choose(tuning.lane_timings, {tuning.guess, std::nullopt}).shape;
        std::vector<LaunchShape> group_shapes{
            lanes}; // the default shape, timed again beside the rest
        for (const GroupShape group : groupCandidates(lanes.lanes))
            group_shapes.push_back({lanes.lanes, group});
        const bool groups_timed = tuner.time(group_shapes, tuning.group_timings);
        tuning.nothing_ran = groups_timed && tuning.group_timings.empty();
        tuning.completed = groups_timed && !tuning.nothing_ran;
        if (tuning.completed) {
            tuning.chosen = choose(tuning.group_timings, lanes).shape;
            tuning.stored = LaunchCache(options.cache_folder)
                                .store(LaunchCache::keyFor(device, tuner.config()), tuning.chosen);
        }
    }
    tuning.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return tuning;
}

} // namespace rc
