// The lane counts a kernel test runs where it lists several. rusticl's compiler is slow on
// each traced program, slower the more lanes it has (as4_mirrors at 256x256: 2 s to build and
// run at 1 lane, 24 s at 16), and the traced tests' programs make up most of its tests' share
// of a cold ctest (docs/performance.md, *CI time*), so there they run at 1 lane alone. Its
// other tests run its default, 16 lanes.
// PoCL's three code generations and Intel's runtime run every count a test lists.
#pragma once

#include "host/opencl/opencl.h"

#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

namespace rc::test {

inline constexpr unsigned kSlowCompilerLanes = 1;

inline bool compilesSlowly(const cl::Device& device)
{
    const std::string platform =
        cl::Platform(device.getInfo<CL_DEVICE_PLATFORM>()).getInfo<CL_PLATFORM_NAME>();
    return platform.find("rusticl") != std::string::npos;
}

// `all`, or on a slow compiler kSlowCompilerLanes alone (the smallest of `all` if it lacks it).
inline std::vector<unsigned> lanesToTest(const cl::Device& device,
                                         std::initializer_list<unsigned> all)
{
    if (!compilesSlowly(device))
        return all;
    if (std::find(all.begin(), all.end(), kSlowCompilerLanes) != all.end())
        return {kSlowCompilerLanes};
    return {std::min(all)};
}

// Whether `lanes` is one of those lanesToTest keeps of `all`.
inline bool laneCountTested(const cl::Device& device, unsigned lanes,
                            std::initializer_list<unsigned> all)
{
    const std::vector<unsigned> kept = lanesToTest(device, all);
    return std::find(kept.begin(), kept.end(), lanes) != kept.end();
}

} // namespace rc::test
