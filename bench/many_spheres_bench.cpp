// Frame time against sphere count (issue 8): our renderer and the Embree baseline side by
// side on the generated scenes of bench/scene_generators.h, at 1920x1080 and 3840x2160.
// Names: ours|embree / field|stack|sphereflake|clutter / count or level / WxH, for example
// ours/field/1000/1920x1080 or embree/sphereflake/4/3840x2160; pick with --benchmark_filter.
// Counters: Mrays_per_s, spheres, and for Embree build_ms (its BVH build).
//
// A frame estimated (from a 1/64-size probe frame) to take longer than --max_frame_seconds
// (default 30) is skipped with a message, so the all-spheres loop does not spend minutes on
// 100,000 spheres; as the renderer gets faster, those cases start running by themselves.
//
//   build/bench/many_spheres_bench --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true --benchmark_format=json > many_spheres.json
#include "bench/scene_generators.h"
#include "host/device.h"
#include "host/renderer.h"
#include "host/scene.h"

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

struct Size {
    int width, height;
    std::string name() const { return std::to_string(width) + "x" + std::to_string(height); }
};

const Size kSizes[] = {{1920, 1080}, {3840, 2160}};

constexpr unsigned kClutterSeed = 7;
constexpr int kProbeDivisor = 8; // the probe frame is 1/8 of each side
double g_max_frame_seconds = 30; // --max_frame_seconds

// A scene of the benchmark, generated, and its renderers built, on first use only, so that
// a filtered run pays for nothing else; shared by both sizes.
class BenchScene {
public:
    BenchScene(std::string name, std::function<Scene()> make)
        : name_(std::move(name)), make_(std::move(make))
    {
    }

    const std::string& name() const { return name_; }

    const Scene& scene()
    {
        if (!scene_)
            scene_ = make_();
        return *scene_;
    }

    Renderer& ours()
    {
        static const cl::Device device = selectDevice(DeviceRequest{}).device;
        if (!ours_)
            ours_ = std::make_unique<Renderer>(device, scene());
        return *ours_;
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
    std::string name_;
    std::function<Scene()> make_;
    std::optional<Scene> scene_;
    std::unique_ptr<Renderer> ours_;
#ifdef RAYCASTER_HAVE_EMBREE
    std::unique_ptr<EmbreeBaseline> embree_;
#endif
};

std::vector<std::shared_ptr<BenchScene>> benchScenes()
{
    std::vector<std::shared_ptr<BenchScene>> out;
    auto add = [&](std::string name, std::function<Scene()> make) {
        out.push_back(std::make_shared<BenchScene>(std::move(name), std::move(make)));
    };
    for (int n : {3, 10, 100, 1000, 10000, 100000})
        add("field/" + std::to_string(n), [n] { return scenes::sphereField(n); });
    add("stack/1000", [] { return scenes::depthStack(1000); });
    for (int level : {3, 4})
        add("sphereflake/" + std::to_string(level), [level] { return scenes::sphereflake(level); });
    add("clutter/1000", [] { return scenes::clutter(1000, kClutterSeed); });
    return out;
}

using RenderFrame = std::function<void(int width, int height, Image& out)>;

// Renders a probe frame (which also warms up allocation and caches) and scales its time
// by the pixel count to the full frame's.
double estimatedFrameSeconds(const RenderFrame& render, Size size)
{
    Image probe;
    const int w = std::max(1, size.width / kProbeDivisor);
    const int h = std::max(1, size.height / kProbeDivisor);
    const auto start = std::chrono::steady_clock::now();
    render(w, h, probe);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return seconds * (double(size.width) * size.height) / (double(w) * h);
}

void timeFrames(benchmark::State& state, const RenderFrame& render, Size size, std::size_t spheres)
{
    const double estimate = estimatedFrameSeconds(render, size);
    if (estimate > g_max_frame_seconds) {
        std::ostringstream why;
        why << std::setprecision(3) << "skipped: about " << estimate
            << " s a frame, over --max_frame_seconds=" << g_max_frame_seconds;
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

void oursFrame(benchmark::State& state, BenchScene& s, Size size)
{
    Renderer& renderer = s.ours();
    timeFrames(
        state, [&](int w, int h, Image& out) { renderer.render(w, h, out); }, size,
        s.scene().spheres.size());
}

#ifdef RAYCASTER_HAVE_EMBREE
void embreeFrame(benchmark::State& state, BenchScene& s, Size size)
{
    const EmbreeBaseline& embree = s.embree();
    timeFrames(
        state, [&](int w, int h, Image& out) { embree.render(w, h, out); }, size,
        s.scene().spheres.size());
    state.counters["build_ms"] = embree.buildMilliseconds();
}
#endif

void registerAll()
{
    for (const auto& s : benchScenes())
        for (const Size& size : kSizes) {
            const std::string suffix = "/" + s->name() + "/" + size.name();
            benchmark::RegisterBenchmark(
                ("ours" + suffix).c_str(),
                [s, size](benchmark::State& st) { oursFrame(st, *s, size); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
#ifdef RAYCASTER_HAVE_EMBREE
            benchmark::RegisterBenchmark(
                ("embree" + suffix).c_str(),
                [s, size](benchmark::State& st) { embreeFrame(st, *s, size); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
#endif
        }
}

// Takes --max_frame_seconds=S out of argv (Google Benchmark refuses flags it does not know).
void takeOwnFlags(int& argc, char** argv)
{
    const char* kFlag = "--max_frame_seconds=";
    int kept = 1;
    for (int k = 1; k < argc; ++k) {
        if (std::strncmp(argv[k], kFlag, std::strlen(kFlag)) == 0)
            g_max_frame_seconds = std::atof(argv[k] + std::strlen(kFlag));
        else
            argv[kept++] = argv[k];
    }
    argc = kept;
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    rc::bench::takeOwnFlags(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    rc::bench::registerAll();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
