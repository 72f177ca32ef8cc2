// Moving the camera: a scripted orbit of 60 steps (6 degrees each, a full turn)
// about the point of the view's axis at sphere 1's depth, each step a new camera and a whole
// frame: the camera's upload, the precision marks, the tile lists (binning and upload), the
// kernel and the read-back. One repetition is one orbit; the counters are the medians over
// its steps, in ms: the step, and each stage of it.
//
// moving/ times the same steps as the window renders them while the camera moves: where a
// whole frame takes longer than the default move budget, at the preview's size
// (viewer/move_preview.h), with the divisor and the whole frame's time as counters.
//
//   POCL_AFFINITY=1 build/bench/camera_bench --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true --benchmark_format=json   (one line)
#include "app/command_line.h"
#include "bench/bench_run.h"
#include "bench/each_device.h"
#include "bench/frame_size.h"
#include "bench/lazy_scene.h"
#include "bench/raytrace_scenes.h"
#include "bench/scene_generators.h"
#include "host/render/renderer.h"
#include "host/scene/camera_motion.h"
#include "viewer/move_preview.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace rc::bench {
namespace {

constexpr int kOrbitSteps = 60;
constexpr double kStepRadians = 2 * std::numbers::pi / kOrbitSteps;

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v)
{
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// The orbit's cameras, the scene's own first.
std::vector<Camera> orbitOf(const Scene& scene)
{
    const Camera& start = scene.camera;
    const CameraAxes axes = cameraAxes(start);
    const Vec3 pivot =
        start.eye + dot(scene.spheres.front().center - start.eye, axes.forward) * axes.forward;
    std::vector<Camera> cameras{start};
    for (int k = 1; k < kOrbitSteps; ++k)
        cameras.push_back(orbit(cameras.back(), pivot, axes.up, kStepRadians, 0));
    return cameras;
}

// The stages of each step, kept per step for their medians.
struct StepTimes {
    std::vector<double> step, camera, marks, binning, lists, kernel, read;

    void add(double step_ms, double camera_ms, const FrameStages& s)
    {
        step.push_back(step_ms);
        camera.push_back(camera_ms);
        marks.push_back(s.marks_ms);
        binning.push_back(s.binning_ms);
        lists.push_back(s.lists_ms);
        kernel.push_back(s.kernel_ms);
        read.push_back(s.read_ms);
    }

    void report(benchmark::State& state) const
    {
        state.counters["step_median_ms"] = median(step);
        state.counters["camera_ms"] = median(camera);
        state.counters["marks_ms"] = median(marks);
        state.counters["binning_ms"] = median(binning);
        state.counters["lists_ms"] = median(lists);
        state.counters["kernel_ms"] = median(kernel);
        state.counters["read_ms"] = median(read);
    }
};

struct OrbitCase {
    std::shared_ptr<LazyScene> scene;
    FrameSize size;
};

constexpr int kWholeFramesTimed = 3; // for the whole frame's median, as the window knows it

// The whole frame's median time at `size`, kernel and read-back.
double wholeFrameMs(Renderer& renderer, FrameSize size, Image& image)
{
    std::vector<double> ms;
    for (int k = 0; k < kWholeFramesTimed; ++k) {
        const Clock::time_point start = Clock::now();
        renderer.render(size.width, size.height, image);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    return median(ms);
}

// `moving`: at the size the window renders while the camera moves, each step's divisor
// from the steps before (viewer/move_preview.h), starting from a whole frame's time.
void orbitSteps(benchmark::State& state, const cl::Device& device, OrbitCase c, bool moving)
{
    const Scene& scene = c.scene->scene();
    Renderer renderer(device, scene);
    const std::vector<Camera> cameras = orbitOf(scene);
    Image image;
    renderer.render(c.size.width, c.size.height, image); // warm-up: program, memory
    MovePreview preview(moving ? kDefaultMoveBudgetMs : 0);
    if (moving) {
        const double whole_ms = wholeFrameMs(renderer, c.size, image);
        preview.wholeFrameTook(whole_ms);
        state.counters["whole_frame_ms"] = whole_ms;
    }
    StepTimes times;
    std::vector<double> divisors;
    std::size_t k = 0;
    for (auto _ : state) {
        k = (k + 1) % cameras.size();
        const int divisor = preview.divisor();
        const Size size = previewSize({c.size.width, c.size.height}, divisor);
        const Clock::time_point start = Clock::now();
        renderer.setCamera(cameras[k]);
        const Clock::time_point camera_set = Clock::now();
        renderer.render(size.width, size.height, image);
        const Clock::time_point end = Clock::now();
        benchmark::DoNotOptimize(image.rgba.data());
        const double step_ms = std::chrono::duration<double, std::milli>(end - start).count();
        times.add(step_ms, std::chrono::duration<double, std::milli>(camera_set - start).count(),
                  renderer.lastFrameStages());
        divisors.push_back(divisor);
        if (divisor > 1) // as the window learns from its frames
            preview.previewTook(step_ms, divisor);
        else
            preview.wholeFrameTook(step_ms);
    }
    times.report(state);
    if (moving)
        state.counters["divisor"] = median(divisors);
    state.SetLabel(renderer.tiling().tiled ? "tile lists" : "all spheres");
}

void registerOrbits()
{
    const FrameSize full_hd{1920, 1080}, quarter{960, 540};
    const auto lazy = [](std::string name, std::function<Scene()> make) {
        return std::make_shared<LazyScene>(std::move(name), std::move(make));
    };
    const std::vector<OrbitCase> cases = {
        {lazy("as4", [] { return as4Scene(); }), full_hd},
        {lazy("field_10000", [] { return scenes::sphereField(10000); }), full_hd},
        {lazy("sphereflake_4", [] { return scenes::sphereflake(4); }), full_hd},
        {lazy("field_100000", [] { return scenes::sphereField(100000); }), full_hd},
        {lazy("sphereflake_4_whitted", [] { return scenes::whittedSphereflake(4); }), quarter},
    };
    forEachDevice([&](const cl::Device& device, const std::string& device_name) {
        for (const bool moving : {false, true})
            for (const OrbitCase& c : cases)
                benchmark::RegisterBenchmark((std::string(moving ? "moving/" : "orbit/") +
                                              device_name + "/" + c.scene->name() + "/" +
                                              c.size.name())
                                                 .c_str(),
                                             [device, c, moving](benchmark::State& st) {
                                                 orbitSteps(st, device, c, moving);
                                             })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime()
                    ->Iterations(kOrbitSteps);
    });
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    return rc::bench::runBenchmarks(argc, argv, rc::bench::registerOrbits);
}
