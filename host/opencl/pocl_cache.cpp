#include "host/opencl/pocl_cache.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rc {

bool isPoclPlatform(const std::string& platform_name)
{
    return platform_name.find(kPoclPlatformName) != std::string::npos;
}

EnvironmentLookup processEnvironment()
{
    return [](const char* name) -> const char* { return std::getenv(name); };
}

bool poclKeepsKernels(const EnvironmentLookup& environment)
{
    const char* kernel_cache = environment("POCL_KERNEL_CACHE");
    return !kernel_cache || kernel_cache[0] == '1';
}

fs::path poclCacheFolder(const EnvironmentLookup& environment)
{
    if (const char* folder = environment("POCL_CACHE_DIR"))
        return folder;
    const fs::path own = poclKeepsKernels(environment) ? "pocl/kcache" : "pocl/uncached";
    const char* xdg_cache_home = environment("XDG_CACHE_HOME");
    if (xdg_cache_home && xdg_cache_home[0] != '\0')
        return xdg_cache_home / own;
    if (const char* home = environment("HOME")) // "" gives "/.cache/...", as in PoCL
        return fs::path(std::string(home) + "/.cache") / own;
    return "/tmp" / own;
}

std::optional<std::string> folderWriteProblem(const fs::path& folder)
{
    std::error_code error;
    if (fs::exists(folder, error) && !fs::is_directory(folder, error))
        return "it is not a folder";
    fs::create_directories(folder, error);
    if (error)
        return "creating it: " + error.message();
    std::string probe = (folder / ".raycaster-write-test-XXXXXX").string();
    const int file = ::mkstemp(probe.data());
    if (file < 0)
        return "creating a file in it: " + std::string(std::strerror(errno));
    ::close(file);
    ::unlink(probe.c_str());
    return std::nullopt;
}

std::optional<std::string> poclCacheVariableProblem(const EnvironmentLookup& environment)
{
    const char* folder = environment("POCL_CACHE_DIR");
    if (!folder || folder[0] != '\0')
        return std::nullopt;
    return "POCL_CACHE_DIR is set but empty; set it to a writable folder, or unset it for "
           "PoCL's default";
}

std::optional<std::string> poclCacheProblem()
{
    const fs::path folder = poclCacheFolder(processEnvironment());
    const auto problem = folderWriteProblem(folder);
    if (!problem)
        return std::nullopt;
    return "PoCL's kernel cache folder \"" + folder.string() + "\" is not writable (" + *problem +
           "); set POCL_CACHE_DIR to a writable folder";
}

} // namespace rc
