// Secondary rays at scale: each Whitted scene at 1920x1080 and 3840x2160, our
// renderer beside the Embree tracer (bench/embree_tracer.h; secondary rays as packets and
// as single rays) and beside our own frame of the same scene untraced (no shadows, no
// mirrors: what a traced frame's cost is measured against), all in the same run. Then the
// cost against sphere count, shadows and mirrors, ours and Embree's, for the log-log plot
// (docs/make_whitted_plot.sh); the sphereflake's shadows and mirrors apart; the drag on
// the sphereflake; and the BVH's and the lights' lists' builds against an eye-ray frame. Counters:
// rays per second by kind; where Embree's frame is timed, its BVH build; for ours, whether
// the program was fp64 throughout or float with the extended path. `ours` is the float
// program, the arithmetic Embree has; `ours_default` what the program renders by default,
// the precise mode's choice (chooseArithmetic) at the largest size, which covers the
// smaller: the extended path or fp64 where spheres are beyond float.
//
//   POCL_AFFINITY=1 build/bench/whitted_bench --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true --benchmark_format=json   (one line)
#include "bench/bench_run.h"
#include "bench/frame_size.h"
#include "bench/lazy_scene.h"
#include "bench/raytrace_scenes.h"
#include "bench/scene_generators.h"
#include "bench/traced_frame_timing.h"
#include "host/accel/bvh.h"
#include "host/accel/light_lists.h"
#include "host/opencl/device.h"
#include "host/render/conditioning.h"
#include "host/render/renderer.h"
#ifdef RAYCASTER_HAVE_EMBREE
#include "bench/embree_tracer.h"
#endif

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace rc::bench {
namespace {

const FrameSize kSizes[] = {{1920, 1080}, {3840, 2160}};
const FrameSize kScalingSize{960, 540};
constexpr unsigned kClutterSeed = 1;
constexpr double kClutterReflectance = 0.3;

// A scene and what renders it, each made on first use, so that a filtered run pays for
// nothing else.
class WhittedScene : public LazyScene {
public:
    using LazyScene::LazyScene;

    Renderer& ours() { return rendererOf(ours_, scene()); }

    Renderer& oursDefault()
    {
        if (!default_) {
            const FrameSize largest = kSizes[std::size(kSizes) - 1];
            const ArithmeticChoice choice =
                chooseArithmetic(Precision::Precise, scene(), largest.width, largest.height,
                                 EditedSphereExponent::AsGiven, device());
            default_ = std::make_unique<Renderer>(device(), scene(), rendererOptionsFor(choice));
        }
        return *default_;
    }

    Renderer& untraced()
    {
        if (!untraced_scene_)
            untraced_scene_ = std::make_unique<Scene>(scenes::withoutTracing(scene()));
        return rendererOf(untraced_, *untraced_scene_);
    }

#ifdef RAYCASTER_HAVE_EMBREE
    const EmbreeTracer& embree(EmbreeSecondary mode)
    {
        auto& slot = mode == EmbreeSecondary::Packets ? packets_ : single_;
        if (!slot)
            slot = std::make_unique<EmbreeTracer>(scene(), mode);
        return *slot;
    }
#endif

private:
    static const cl::Device& device()
    {
        static const cl::Device d = selectDevice(DeviceRequest{}).device;
        return d;
    }

    static Renderer& rendererOf(std::unique_ptr<Renderer>& slot, const Scene& scene)
    {
        if (!slot)
            slot = std::make_unique<Renderer>(device(), scene);
        return *slot;
    }

    std::unique_ptr<Scene> untraced_scene_;
    std::unique_ptr<Renderer> ours_, untraced_, default_;
#ifdef RAYCASTER_HAVE_EMBREE
    std::unique_ptr<EmbreeTracer> packets_, single_;
#endif
};

using Scenes = std::vector<std::shared_ptr<WhittedScene>>;

void oursFrame(benchmark::State& state, Renderer& renderer, FrameSize size)
{
    Image image;
    timeCountedFrames(state, renderer, size, image);
    state.counters["bvh"] = renderer.config().bvh ? 1 : 0;
    state.counters["fp64"] = renderer.config().arithmetic == KernelArithmetic::Double ? 1 : 0;
    state.counters["extended"] = renderer.config().extended != ExtendedPath::None ? 1 : 0;
}

#ifdef RAYCASTER_HAVE_EMBREE
void embreeFrame(benchmark::State& state, const EmbreeTracer& embree, FrameSize size)
{
    Image image;
    EmbreeRayCounts rays = embree.render(size.width, size.height, image);
    for (auto _ : state) {
        rays = embree.render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    reportRayRates(state, double(rays.eye), double(rays.shadow), double(rays.reflected));
    state.counters["build_ms"] = embree.buildMilliseconds();
}
#endif

// The BVH's host build, once per iteration (it is built once per scene).
void bvhBuild(benchmark::State& state, WhittedScene& s)
{
    for (auto _ : state) {
        const Bvh bvh = buildBvh(s.scene().spheres);
        benchmark::DoNotOptimize(bvh.nodes.data());
    }
    state.counters["spheres"] = double(s.scene().spheres.size());
}

// The point lights' cell lists' host build, once per iteration (once per scene).
void lightListsBuild(benchmark::State& state, WhittedScene& s)
{
    std::size_t entries = 0;
    for (auto _ : state) {
        const LightLists lists = buildLightLists(s.scene());
        entries = lists.entries.size();
        benchmark::DoNotOptimize(lists.entries.data());
    }
    state.counters["spheres"] = double(s.scene().spheres.size());
    state.counters["entries"] = double(entries);
}

void registerSides(const std::shared_ptr<WhittedScene>& s, FrameSize size, bool untraced)
{
    const std::string suffix = "/" + s->name() + "/" + size.name();
    const auto spheres = [s](benchmark::State& st) {
        st.counters["spheres"] = double(s->scene().spheres.size());
    };
    registerFrameBenchmark("ours" + suffix, [=](benchmark::State& st) {
        oursFrame(st, s->ours(), size);
        spheres(st);
    });
    if (untraced) {
        registerFrameBenchmark("ours_untraced" + suffix, [=](benchmark::State& st) {
            oursFrame(st, s->untraced(), size);
            spheres(st);
        });
        registerFrameBenchmark("ours_default" + suffix, [=](benchmark::State& st) {
            oursFrame(st, s->oursDefault(), size);
            spheres(st);
        });
    }
#ifdef RAYCASTER_HAVE_EMBREE
    registerFrameBenchmark("embree_packets" + suffix, [=](benchmark::State& st) {
        embreeFrame(st, s->embree(EmbreeSecondary::Packets), size);
        spheres(st);
    });
    registerFrameBenchmark("embree_single" + suffix, [=](benchmark::State& st) {
        embreeFrame(st, s->embree(EmbreeSecondary::SingleRays), size);
        spheres(st);
    });
#endif
}

void registerAll()
{
    const auto scene = [](std::string name, std::function<Scene()> make) {
        return std::make_shared<WhittedScene>(std::move(name), std::move(make));
    };
    const Scenes issue_scenes = {
        scene("sphereflake_4", [] { return scenes::whittedSphereflake(4); }),
        scene("field_10000", [] { return scenes::shadowedField(10000, true); }),
        scene("clutter_1000",
              [] { return scenes::tracedClutter(1000, kClutterSeed, kClutterReflectance); }),
        scene("field_100000", [] { return scenes::shadowedField(100000, false); }),
        scene("as4_mirrors", [] { return scenes::as4Mirrors(); }),
    };
    for (const auto& s : issue_scenes)
        for (const FrameSize& size : kSizes)
            registerSides(s, size, true);
    for (const FrameSize& size : kSizes)
        registerFrameBenchmark("ours_drag/sphereflake_4/" + size.name(),
                               [s = issue_scenes.front(), size](benchmark::State& st) {
                                   timeDrag(st, s->ours(), size);
                               });
    // cost against sphere count: shadows alone (the field, both lights), and mirrors with
    // shadows (the clutter)
    for (int count : {100, 1000, 10000, 100000}) {
        const std::string n = std::to_string(count);
        registerSides(
            scene("scaling_shadows_" + n, [count] { return scenes::shadowedField(count, true); }),
            kScalingSize, false);
        registerSides(scene("scaling_mirrors_" + n,
                            [count] {
                                return scenes::tracedClutter(count, kClutterSeed,
                                                             kClutterReflectance);
                            }),
                      kScalingSize, false);
    }
    // the sphereflake's cost split: its shadows alone (max_depth 0), its mirrors alone
    registerSides(scene("sphereflake_4_shadows_only",
                        [] {
                            Scene s = scenes::whittedSphereflake(4);
                            s.max_depth = 0;
                            return s;
                        }),
                  kSizes[0], false);
    registerSides(scene("sphereflake_4_mirrors_only",
                        [] {
                            Scene s = scenes::whittedSphereflake(4);
                            for (Light& l : s.lights)
                                if (auto* p = std::get_if<PointLight>(&l))
                                    p->shadows = false;
                            return s;
                        }),
                  kSizes[0], false);
    const auto hundred_thousand = issue_scenes[3];
    registerFrameBenchmark("bvh_build/field_100000", [hundred_thousand](benchmark::State& st) {
        bvhBuild(st, *hundred_thousand);
    });
    for (const auto& s : {issue_scenes[0], hundred_thousand})
        registerFrameBenchmark("light_lists_build/" + s->name(),
                               [s](benchmark::State& st) { lightListsBuild(st, *s); });
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    return rc::bench::runBenchmarks(argc, argv, rc::bench::registerAll);
}
