// Reading a scene file, against sphere count: the loader (simdjson, then the range checks),
// the fast reader alone, and the checked reader (nlohmann) that words the refusals, which
// every file would take without the fast one. The text is the sphere field of
// many_spheres_bench (bench/scene_generators.h) as make_scene writes it; reading it from
// disk is left out.
// Names: scene_load/<reader>/<spheres>.
//
//   build/bench/scene_load_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include "bench/scene_generators.h"
#include "bench/scene_json.h"
#include "host/scene/checked_scene_reader.h"
#include "host/scene/fast_scene_reader.h"
#include "host/scene/scene_file.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <string>

namespace rc::bench {
namespace {

constexpr int kImageSide = 512;

void readEach(benchmark::State& state, const std::function<std::size_t(const std::string&)>& read)
{
    const std::string text =
        scenes::sceneFileText(scenes::sphereField(int(state.range(0))), kImageSide, kImageSide);
    for (auto _ : state)
        benchmark::DoNotOptimize(read(text));
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(text.size()));
}

void loader(benchmark::State& state)
{
    readEach(state, [](const std::string& text) {
        return parseSceneFile(text, "field.json").scene.spheres.size();
    });
}

void fast(benchmark::State& state)
{
    readEach(state,
             [](const std::string& text) { return readSceneFast(text)->scene.spheres.size(); });
}

void checked(benchmark::State& state)
{
    readEach(state, [](const std::string& text) {
        return readSceneChecked(text, "field.json").scene.spheres.size();
    });
}

constexpr int kFewest = 1000, kMost = 100000, kStep = 10;

BENCHMARK(loader)
    ->Name("scene_load/loader")
    ->RangeMultiplier(kStep)
    ->Range(kFewest, kMost)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(fast)
    ->Name("scene_load/fast")
    ->RangeMultiplier(kStep)
    ->Range(kFewest, kMost)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(checked)
    ->Name("scene_load/checked")
    ->RangeMultiplier(kStep)
    ->Range(kFewest, kMost)
    ->Unit(benchmark::kMillisecond);

} // namespace
} // namespace rc::bench

BENCHMARK_MAIN();
