// Finding OpenCL platforms and devices and picking one, as the command line asks.
#pragma once

#include "host/opencl/opencl.h"
#include "host/opencl/pocl_cache.h"

#include <optional>
#include <string>
#include <vector>

namespace rc {

enum class DeviceKind {
    Default, // the first GPU, else the CPU device expected fastest (cpuPlatformRank)
    Cpu,     // the CPU device expected fastest, as for Default
    Gpu,
    All, // the first device of any type
};

// -p / -d / -t on the command line.
struct DeviceRequest {
    std::optional<unsigned> platform; // index into the platform list
    std::optional<unsigned> device;   // index into that platform's devices of `kind`
    DeviceKind kind = DeviceKind::Default;
};

struct DeviceChoice {
    cl::Device device;
    unsigned platform_index = 0;
    unsigned device_index = 0;
    std::string platform_name;
};

// All platforms; an empty list (not an error) when the ICD loader finds none.
std::vector<cl::Platform> findPlatforms();

// CPU platforms by their AS4 frame at 3840x2160, fastest first (docs/performance.md, *OpenCL
// implementations*): PoCL, Intel's runtime, rusticl on llvmpipe. Matched as parts of
// CL_PLATFORM_NAME; a platform in neither list ranks after the first and before the second.
inline constexpr const char* kFastCpuPlatforms[] = {kPoclPlatformName, "Intel(R) OpenCL"};
inline constexpr const char* kSlowCpuPlatforms[] = {"rusticl", "Clover"};

// The rank of a platform for the default CPU device: lower is expected faster.
unsigned cpuPlatformRank(const std::string& platform_name);

// Throws RuntimeFailure with a one-line reason when nothing matches.
DeviceChoice selectDevice(const DeviceRequest& request);

// selectDevice's reasons, built from what it found, so that they can be checked without
// devices. With -p / -d a DeviceKind::Default request counts devices of every type.
// "no OpenCL GPU device on any of the 2 platform(s): NAME, NAME (see --list-devices)"
std::string noDeviceMessage(DeviceKind kind, const std::vector<std::string>& platform_names);
// "platform 0 (NAME) has no GPU device (see --list-devices)"
std::string noDeviceOnPlatformMessage(DeviceKind kind, unsigned platform,
                                      const std::string& platform_name);
// "device index 5 is out of range: platform 0 (NAME) has 1 device(s), indices 0..0 (...)"
std::string deviceIndexMessage(DeviceKind kind, unsigned device, unsigned platform,
                               const std::string& platform_name, std::size_t device_count);

// "pthread-skylake (Portable Computing Language), CPU, platform 0 device 0"
std::string describeChoice(const DeviceChoice& choice);

// The --list-devices text: every platform and device with the facts that matter here.
std::string listDevices();

bool deviceSupportsDouble(const cl::Device& device);
bool deviceHasExtension(const cl::Device& device, const std::string& extension);
std::string deviceTypeName(cl_device_type type);

} // namespace rc
