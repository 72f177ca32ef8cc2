// What every frame benchmark of bench/ does around its own registrations: frames timed in
// real time and reported in milliseconds, and Google Benchmark's main with the CPU in the
// report's context (bench/cpu_context.h).
#pragma once

#include "bench/cpu_context.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <string>
#include <utility>

namespace rc::bench {

// `run` as the benchmark `name`: one frame per iteration, wall-clock time, in ms.
inline void registerFrameBenchmark(const std::string& name,
                                   std::function<void(benchmark::State&)> run)
{
    benchmark::RegisterBenchmark(name.c_str(), std::move(run))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

// A benchmark program's main: `registerAll` adds its benchmarks, which then run as the
// command line says.
inline int runBenchmarks(int argc, char** argv, const std::function<void()>& registerAll)
{
    benchmark::Initialize(&argc, argv);
    addCpuContext();
    registerAll();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

} // namespace rc::bench
