// The CPU a benchmark ran on, in its JSON's context: vendor and model as /proc/cpuinfo
// names them, and the widest x86 vector ISA the kernel compilers can target there. Every
// figure in docs/ names the machine it came from; this keeps the name beside the numbers.
#pragma once

#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

namespace rc::bench {

// The value of the first "key : value" line of /proc/cpuinfo with that key, or "".
inline std::string cpuInfoField(const std::string& key)
{
    std::ifstream info("/proc/cpuinfo");
    std::string line;
    while (std::getline(info, line)) {
        const auto colon = line.find(':');
        if (colon == std::string::npos || line.compare(0, key.size(), key) != 0)
            continue;
        const auto start = line.find_first_not_of(' ', colon + 1);
        return start == std::string::npos ? "" : line.substr(start);
    }
    return "";
}

inline std::string vectorIsa()
{
    if (__builtin_cpu_supports("avx512f"))
        return "AVX-512";
    if (__builtin_cpu_supports("avx2"))
        return __builtin_cpu_supports("fma") ? "AVX2+FMA" : "AVX2";
    return "SSE";
}

inline void addCpuContext()
{
    benchmark::AddCustomContext("cpu_vendor", cpuInfoField("vendor_id"));
    benchmark::AddCustomContext("cpu_model", cpuInfoField("model name"));
    benchmark::AddCustomContext("cpu_vector_isa", vectorIsa());
}

} // namespace rc::bench
