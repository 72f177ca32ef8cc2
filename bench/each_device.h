// Every OpenCL device of every platform, named as the kernel benchmarks name them
// ("CPU0.0": type, platform index, device index), for registering per device.
#pragma once

#include "host/opencl/device.h"

#include <functional>
#include <string>
#include <vector>

namespace rc::bench {

inline void forEachDevice(const std::function<void(const cl::Device&, const std::string&)>& visit)
{
    const auto platforms = findPlatforms();
    for (unsigned p = 0; p < platforms.size(); ++p) {
        std::vector<cl::Device> devices;
        platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &devices);
        for (unsigned d = 0; d < devices.size(); ++d)
            visit(devices[d], deviceTypeName(devices[d].getInfo<CL_DEVICE_TYPE>()) +
                                  std::to_string(p) + "." + std::to_string(d));
    }
}

} // namespace rc::bench
