#include "host/opencl/device.h"

#include "host/errors.h"
#include "host/opencl/pocl_cache.h"

#include <algorithm>
#include <iterator>
#include <sstream>

namespace rc {

namespace {

constexpr cl_int kPlatformNotFoundKhr = -1001;

cl_device_type clTypeFor(DeviceKind kind)
{
    switch (kind) {
    case DeviceKind::Cpu:
        return CL_DEVICE_TYPE_CPU;
    case DeviceKind::Gpu:
        return CL_DEVICE_TYPE_GPU;
    case DeviceKind::Default:
    case DeviceKind::All:
        break;
    }
    return CL_DEVICE_TYPE_ALL;
}

// "GPU " and "CPU " for -t gpu / cpu, "" for devices of any type.
std::string typeWord(DeviceKind kind)
{
    switch (kind) {
    case DeviceKind::Cpu:
        return "CPU ";
    case DeviceKind::Gpu:
        return "GPU ";
    case DeviceKind::Default:
    case DeviceKind::All:
        break;
    }
    return "";
}

// `message`, with PoCL's kernel cache folder named when PoCL is one of the platforms that
// had no device and that folder is unwritable: PoCL then hides its devices
// (clGetDeviceIDs answers CL_DEVICE_NOT_FOUND).
std::string withPoclCacheProblem(std::string message, const std::vector<std::string>& names)
{
    if (std::any_of(names.begin(), names.end(), isPoclPlatform))
        if (const auto problem = poclCacheProblem())
            message += "; " + *problem;
    return message;
}

std::string platformLabel(unsigned platform, const std::string& platform_name)
{
    return "platform " + std::to_string(platform) + " (" + platform_name + ")";
}

// A platform's devices of `type`; none (rather than an exception) when it has none.
std::vector<cl::Device> devicesOf(const cl::Platform& platform, cl_device_type type)
{
    std::vector<cl::Device> devices;
    try {
        platform.getDevices(type, &devices);
    } catch (const cl::Error& e) {
        if (e.err() != CL_DEVICE_NOT_FOUND)
            throw;
        devices.clear();
    }
    return devices;
}

std::optional<DeviceChoice> firstOfType(const std::vector<cl::Platform>& platforms,
                                        cl_device_type type)
{
    for (unsigned p = 0; p < platforms.size(); ++p) {
        auto devices = devicesOf(platforms[p], type);
        if (!devices.empty())
            return DeviceChoice{devices.front(), p, 0, platforms[p].getInfo<CL_PLATFORM_NAME>()};
    }
    return std::nullopt;
}

// The CPU device of the platform expected fastest (cpuPlatformRank), the first such
// platform on a tie.
std::optional<DeviceChoice> fastestCpu(const std::vector<cl::Platform>& platforms)
{
    std::optional<DeviceChoice> best;
    unsigned best_rank = 0;
    for (unsigned p = 0; p < platforms.size(); ++p) {
        auto devices = devicesOf(platforms[p], CL_DEVICE_TYPE_CPU);
        const std::string name = platforms[p].getInfo<CL_PLATFORM_NAME>();
        const unsigned rank = cpuPlatformRank(name);
        if (!devices.empty() && (!best || rank < best_rank)) {
            best = DeviceChoice{devices.front(), p, 0, name};
            best_rank = rank;
        }
    }
    return best;
}

std::string platformsHint()
{
    return "no OpenCL platform found (install an ICD such as pocl-opencl-icd, or check "
           "OCL_ICD_VENDORS)";
}

} // namespace

std::vector<cl::Platform> findPlatforms()
{
    // Workaround (PoCL 3.1): it aborts the process (SIGABRT) when it loads with
    // POCL_CACHE_DIR set but empty.
    if (const auto problem = poclCacheVariableProblem(processEnvironment()))
        throw RuntimeFailure(*problem);
    std::vector<cl::Platform> platforms;
    try {
        cl::Platform::get(&platforms);
    } catch (const cl::Error& e) {
        if (e.err() != kPlatformNotFoundKhr)
            throw;
        platforms.clear();
    }
    return platforms;
}

DeviceChoice selectDevice(const DeviceRequest& request)
{
    const auto platforms = findPlatforms();
    if (platforms.empty())
        throw RuntimeFailure(platformsHint());

    if (request.platform || request.device) {
        const unsigned p = request.platform.value_or(0);
        if (p >= platforms.size())
            throw RuntimeFailure("platform index " + std::to_string(p) + " is out of range: " +
                                 std::to_string(platforms.size()) + " platform(s), indices 0.." +
                                 std::to_string(platforms.size() - 1) + " (see --list-devices)");
        const std::string name = platforms[p].getInfo<CL_PLATFORM_NAME>();
        const auto devices = devicesOf(platforms[p], clTypeFor(request.kind));
        const unsigned d = request.device.value_or(0);
        if (devices.empty())
            throw RuntimeFailure(
                withPoclCacheProblem(noDeviceOnPlatformMessage(request.kind, p, name), {name}));
        if (d >= devices.size())
            throw RuntimeFailure(deviceIndexMessage(request.kind, d, p, name, devices.size()));
        return DeviceChoice{devices[d], p, d, name};
    }

    std::optional<DeviceChoice> choice;
    if (request.kind == DeviceKind::Default) {
        choice = firstOfType(platforms, CL_DEVICE_TYPE_GPU);
        if (!choice)
            choice = fastestCpu(platforms);
    } else if (request.kind == DeviceKind::Cpu) {
        choice = fastestCpu(platforms);
    } else {
        choice = firstOfType(platforms, clTypeFor(request.kind));
    }
    if (!choice) {
        std::vector<std::string> names;
        for (const auto& platform : platforms)
            names.push_back(platform.getInfo<CL_PLATFORM_NAME>());
        throw RuntimeFailure(withPoclCacheProblem(noDeviceMessage(request.kind, names), names));
    }
    return *choice;
}

unsigned cpuPlatformRank(const std::string& platform_name)
{
    const auto named = [&](const char* part) {
        return platform_name.find(part) != std::string::npos;
    };
    const unsigned fast = unsigned(std::size(kFastCpuPlatforms));
    for (unsigned rank = 0; rank < fast; ++rank)
        if (named(kFastCpuPlatforms[rank]))
            return rank;
    for (unsigned rank = 0; rank < std::size(kSlowCpuPlatforms); ++rank)
        if (named(kSlowCpuPlatforms[rank]))
            return fast + 1 + rank;
    return fast; // unknown: after the measured fast ones, before the measured slow ones
}

std::string noDeviceMessage(DeviceKind kind, const std::vector<std::string>& platform_names)
{
    // The default looks for a GPU, then a CPU device: an accelerator alone is not taken.
    const std::string type = kind == DeviceKind::Default ? "GPU or CPU " : typeWord(kind);
    std::string names;
    for (const auto& name : platform_names)
        names += (names.empty() ? "" : ", ") + name;
    return "no OpenCL " + type + "device on any of the " + std::to_string(platform_names.size()) +
           " platform(s): " + names + " (see --list-devices)";
}

std::string noDeviceOnPlatformMessage(DeviceKind kind, unsigned platform,
                                      const std::string& platform_name)
{
    return platformLabel(platform, platform_name) + " has no " + typeWord(kind) +
           "device (see --list-devices)";
}

std::string deviceIndexMessage(DeviceKind kind, unsigned device, unsigned platform,
                               const std::string& platform_name, std::size_t device_count)
{
    return "device index " + std::to_string(device) +
           " is out of range: " + platformLabel(platform, platform_name) + " has " +
           std::to_string(device_count) + " " + typeWord(kind) + "device(s), indices 0.." +
           std::to_string(device_count - 1) + " (see --list-devices)";
}

std::string deviceTypeName(cl_device_type type)
{
    if (type & CL_DEVICE_TYPE_GPU)
        return "GPU";
    if (type & CL_DEVICE_TYPE_CPU)
        return "CPU";
    if (type & CL_DEVICE_TYPE_ACCELERATOR)
        return "accelerator";
    return "other";
}

std::string describeChoice(const DeviceChoice& choice)
{
    std::ostringstream out;
    out << choice.device.getInfo<CL_DEVICE_NAME>() << " (" << choice.platform_name << "), "
        << deviceTypeName(choice.device.getInfo<CL_DEVICE_TYPE>()) << ", platform "
        << choice.platform_index << " device " << choice.device_index;
    return out.str();
}

bool deviceHasExtension(const cl::Device& device, const std::string& extension)
{
    std::istringstream names(device.getInfo<CL_DEVICE_EXTENSIONS>());
    std::string name;
    while (names >> name)
        if (name == extension)
            return true;
    return false;
}

bool deviceSupportsDouble(const cl::Device& device)
{
    return device.getInfo<CL_DEVICE_DOUBLE_FP_CONFIG>() != 0 ||
           deviceHasExtension(device, "cl_khr_fp64");
}

std::string listDevices()
{
    const auto platforms = findPlatforms();
    if (platforms.empty())
        throw RuntimeFailure(platformsHint());
    std::ostringstream out;
    for (unsigned p = 0; p < platforms.size(); ++p) {
        out << "platform " << p << ": " << platforms[p].getInfo<CL_PLATFORM_NAME>() << " ("
            << platforms[p].getInfo<CL_PLATFORM_VERSION>() << ")\n";
        const auto devices = devicesOf(platforms[p], CL_DEVICE_TYPE_ALL);
        for (unsigned d = 0; d < devices.size(); ++d) {
            const auto& dev = devices[d];
            out << "  device " << d << ": " << dev.getInfo<CL_DEVICE_NAME>() << ", "
                << deviceTypeName(dev.getInfo<CL_DEVICE_TYPE>()) << ", "
                << dev.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>()
                << " compute units, float vector width "
                << dev.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT>()
                << (deviceSupportsDouble(dev) ? ", fp64" : ", no fp64")
                << (deviceHasExtension(dev, "cl_khr_gl_sharing") ? ", gl sharing" : "") << "\n";
        }
    }
    return out.str();
}

} // namespace rc
