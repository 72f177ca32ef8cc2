// Frame time against sphere count: our renderer and the Embree baseline side by
// side on the generated scenes of bench/scene_generators.h, at 1920x1080 and 3840x2160.
// Names: ours|ours_all_spheres|embree / field|stack|sphereflake|clutter|around_eye|covering /
// field|stack|sphereflake|clutter / count or level / WxH, for example ours/field/1000/1920x1080 or
// embree/sphereflake/4/3840x2160; pick with
// --benchmark_filter. ours is the default renderer, ours_all_spheres the all-spheres loop
// (TileMode::Never). Counters: Mrays_per_s, spheres; for ours binning_ms, tests_per_pixel and
// tiled; for Embree build_ms (its BVH build). binning/<scene>/<size> times the host's binning
// alone (binSpheres for the default float kernel, entries counter), each iteration anew.
//
// A frame estimated (from a 1/64-size probe frame) to take longer than --max_frame_seconds
// (default 30) is skipped with a message, so the all-spheres loop does not spend minutes on
// 100,000 spheres; as the renderer gets faster, those cases start running by themselves.
//
//   build/bench/many_spheres_bench --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true --benchmark_format=json > many_spheres.json
#include "bench/cpu_context.h"
#include "bench/frame_size.h"
#include "bench/lazy_scene.h"
#include "bench/scene_generators.h"
#include "host/opencl/device.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"
#include "host/tiles/tile_binning.h"

#ifdef RAYCASTER_HAVE_EMBREE
#include "bench/embree_baseline.h"
#endif

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace rc::bench {
namespace {

const FrameSize kSizes[] = {{1920, 1080}, {3840, 2160}};

constexpr unsigned kClutterSeed = 7;
constexpr int kProbeDivisor = 8;               // the probe frame is 1/8 of each side
constexpr double kDefaultMaxFrameSeconds = 30; // --max_frame_seconds

// A scene of the benchmark, generated, and its renderers built, on first use only, so that
// a filtered run pays for nothing else; shared by both sizes.
class BenchScene : public LazyScene {
public:
    using LazyScene::LazyScene;

    // The default renderer (tile lists where the cost rule takes them), or with `mode`.
    Renderer& ours(TileMode mode)
    {
        static const cl::Device device = selectDevice(DeviceRequest{}).device;
        auto& slot = mode == TileMode::Never    ? all_spheres_
                     : mode == TileMode::Always ? tiles_on_
                                                : ours_;
        if (!slot) {
            RendererOptions options;
            options.tiles = mode;
            slot = std::make_unique<Renderer>(device, scene(), options);
        }
        return *slot;
    }

#ifdef RAYCASTER_HAVE_EMBREE
    EmbreeBaseline& embree()
    {
        if (!embree_)
            embree_ = std::make_unique<EmbreeBaseline>(scene());
        return *embree_;
    }
#endif

private:
    std::unique_ptr<Renderer> ours_, all_spheres_, tiles_on_;
#ifdef RAYCASTER_HAVE_EMBREE
    std::unique_ptr<EmbreeBaseline> embree_;
#endif
};

// The cost rule's two extremes (renderer.cpp): `count` spheres that each cover the whole
// view, either around the eye (every tile lists every sphere and the early exit can never
// fire: the lists' worst case) or one behind another in front of it (every tile lists
// every sphere, but the first one hit ends the walk).
Scene coveringSpheres(int count, bool around_eye)
{
    constexpr double kAroundRadius = 5, kAroundStep = 1, kAroundOffset = -0.5;
    constexpr double kFrontRadius = 150, kFrontDepth = -200, kFrontStep = -10;
    constexpr double kJitter = 0.01; // no two exactly concentric
    Scene s = as4Scene();
    const Sphere proto = s.spheres.front();
    s.spheres.clear();
    for (int k = 0; k < count; ++k) {
        Sphere sphere = proto;
        sphere.center = {kJitter * k, 0, around_eye ? kAroundOffset : kFrontDepth + kFrontStep * k};
        sphere.radius = around_eye ? kAroundRadius + kAroundStep * k : kFrontRadius;
        s.spheres.push_back(sphere);
    }
    return s;
}

std::vector<std::shared_ptr<BenchScene>> benchScenes()
{
    std::vector<std::shared_ptr<BenchScene>> out;
    auto add = [&](std::string name, std::function<Scene()> make) {
        out.push_back(std::make_shared<BenchScene>(std::move(name), std::move(make)));
    };
    add("as4", [] { return as4Scene(); });
    for (int n : {3, 10, 100, 1000, 10000, 100000})
        add("field/" + std::to_string(n), [n] { return scenes::sphereField(n); });
    add("stack/1000", [] { return scenes::depthStack(1000); });
    for (int level : {3, 4})
        add("sphereflake/" + std::to_string(level), [level] { return scenes::sphereflake(level); });
    add("clutter/1000", [] { return scenes::clutter(1000, kClutterSeed); });
    for (int n : {1, 3, 8}) {
        add("around_eye/" + std::to_string(n), [n] { return coveringSpheres(n, true); });
        add("covering/" + std::to_string(n), [n] { return coveringSpheres(n, false); });
    }
    return out;
}

using RenderFrame = std::function<void(int width, int height, Image& out)>;

// Renders a probe frame twice and scales the second's time by the pixel count to the full
// frame's. The first warms up allocation and caches, and may include the driver's compile
// for a new launch shape (PoCL builds a work-group function per shape, a long compile with
// an empty cache: docs/performance.md, *Start-up*), which scaled by 64 would look like a
// frame of many seconds.
double estimatedFrameSeconds(const RenderFrame& render, FrameSize size)
{
    Image probe;
    const int w = std::max(1, size.width / kProbeDivisor);
    const int h = std::max(1, size.height / kProbeDivisor);
    render(w, h, probe);
    const auto start = std::chrono::steady_clock::now();
    render(w, h, probe);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return seconds * (double(size.width) * size.height) / (double(w) * h);
}

// A benchmark's frame estimate, taken by its first repetition and kept for the others, so
// that a frame near --max_frame_seconds (sphereflake 4 at 4K, every sphere) runs in every
// repetition or in none. Workaround (Google Benchmark 1.7.1): it aborts on repetitions of
// unequal iteration counts (statistics.cc:135).
using FrameEstimate = std::shared_ptr<std::optional<double>>;

void timeFrames(benchmark::State& state, const RenderFrame& render, FrameSize size,
                std::size_t spheres, double max_seconds, const FrameEstimate& first_estimate)
{
    if (!*first_estimate)
        *first_estimate = estimatedFrameSeconds(render, size);
    const double estimate = **first_estimate;
    if (estimate > max_seconds) {
        std::ostringstream why;
        why << std::setprecision(3) << "skipped: about " << estimate
            << " s a frame, over --max_frame_seconds=" << max_seconds;
        state.SkipWithError(why.str().c_str());
        return;
    }
    Image image;
    render(size.width, size.height, image); // warm-up at full size: buffers, first run
    for (auto _ : state) {
        render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    const double rays = double(size.width) * size.height;
    state.counters["Mrays_per_s"] =
        benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["spheres"] = double(spheres);
}

// Counters beyond timeFrames': whether the frame walked tile lists, the binning's host
// time (once per camera and size, not per frame), and the spheres a pixel tests on average.
void oursFrame(benchmark::State& state, BenchScene& s, FrameSize size, TileMode mode,
               double max_seconds, const FrameEstimate& estimate)
{
    Renderer& renderer = s.ours(mode);
    timeFrames(
        state, [&](int w, int h, Image& out) { renderer.render(w, h, out); }, size,
        s.scene().spheres.size(), max_seconds, estimate);
    const TilingStats& t = renderer.tiling();
    state.counters["tiled"] = t.tiled ? 1 : 0;
    state.counters["binning_ms"] = t.binning_ms;
    state.counters["tests_per_pixel"] =
        t.tiles ? t.mean_list_per_pixel : double(s.scene().spheres.size());
}

// The tile lists the default renderer bins, once per iteration: what a camera or size change
// costs on the host before its first frame.
void binning(benchmark::State& state, BenchScene& s, FrameSize size)
{
    const TileGrid grid(size.width, size.height, kDefaultTileSize);
    const BinningTolerance tolerance = BinningTolerance::wellConditionedFloat();
    std::size_t entries = 0;
    for (auto _ : state) {
        const TileLists lists = binSpheres(s.scene(), grid, tolerance, kMaxTileEntries);
        entries = lists.entries.size();
        benchmark::DoNotOptimize(lists.entries.data());
    }
    state.counters["entries"] = double(entries);
    state.counters["spheres"] = double(s.scene().spheres.size());
}

#ifdef RAYCASTER_HAVE_EMBREE
void embreeFrame(benchmark::State& state, BenchScene& s, FrameSize size, double max_seconds,
                 const FrameEstimate& estimate)
{
    const EmbreeBaseline& embree = s.embree();
    timeFrames(
        state, [&](int w, int h, Image& out) { embree.render(w, h, out); }, size,
        s.scene().spheres.size(), max_seconds, estimate);
    state.counters["build_ms"] = embree.buildMilliseconds();
}
#endif

FrameEstimate newEstimate()
{
    return std::make_shared<std::optional<double>>();
}

void registerAll(double max_seconds)
{
    for (const auto& s : benchScenes())
        for (const FrameSize& size : kSizes) {
            const std::string suffix = "/" + s->name() + "/" + size.name();
            benchmark::RegisterBenchmark(("ours" + suffix).c_str(),
                                         [=, e = newEstimate()](benchmark::State& st) {
                                             oursFrame(st, *s, size, TileMode::Auto, max_seconds,
                                                       e);
                                         })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
            const bool crossover =
                s->name().rfind("around_eye", 0) == 0 || s->name().rfind("covering", 0) == 0;
            if (crossover)
                benchmark::RegisterBenchmark(("ours_tiles_on" + suffix).c_str(),
                                             [=, e = newEstimate()](benchmark::State& st) {
                                                 oursFrame(st, *s, size, TileMode::Always,
                                                           max_seconds, e);
                                             })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            benchmark::RegisterBenchmark(("binning" + suffix).c_str(),
                                         [=](benchmark::State& st) { binning(st, *s, size); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
            benchmark::RegisterBenchmark(("ours_all_spheres" + suffix).c_str(),
                                         [=, e = newEstimate()](benchmark::State& st) {
                                             oursFrame(st, *s, size, TileMode::Never, max_seconds,
                                                       e);
                                         })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
#ifdef RAYCASTER_HAVE_EMBREE
            benchmark::RegisterBenchmark(("embree" + suffix).c_str(),
                                         [=, e = newEstimate()](benchmark::State& st) {
                                             embreeFrame(st, *s, size, max_seconds, e);
                                         })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
#endif
        }
}

// Takes --max_frame_seconds=S out of argv (Google Benchmark refuses flags it does not know).
double takeOwnFlags(int& argc, char** argv)
{
    double max_seconds = kDefaultMaxFrameSeconds;
    const char* kFlag = "--max_frame_seconds=";
    int kept = 1;
    for (int k = 1; k < argc; ++k) {
        if (std::strncmp(argv[k], kFlag, std::strlen(kFlag)) == 0)
            max_seconds = std::atof(argv[k] + std::strlen(kFlag));
        else
            argv[kept++] = argv[k];
    }
    argc = kept;
    return max_seconds;
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    const double max_frame_seconds = rc::bench::takeOwnFlags(argc, argv);
    benchmark::Initialize(&argc, argv);
    rc::bench::addCpuContext();
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    rc::bench::registerAll(max_frame_seconds);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
