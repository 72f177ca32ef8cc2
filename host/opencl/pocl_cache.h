// PoCL's kernel cache folder and whether it can be written. PoCL reports a cache folder it
// cannot use only indirectly: when it cannot create the folder, clGetDeviceIDs answers
// CL_DEVICE_NOT_FOUND ("no device"); when it cannot write a file there, clBuildProgram
// answers CL_BUILD_PROGRAM_FAILURE with a log that says nothing of why. The messages for
// those failures name the folder when it really is unwritable.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace rc {

// The name PoCL gives its platform (CL_PLATFORM_NAME).
inline constexpr const char* kPoclPlatformName = "Portable Computing Language";

// Whether a platform of that name is PoCL.
bool isPoclPlatform(const std::string& platform_name);

// A variable's value, or nullptr when it is not set (std::getenv's contract).
using EnvironmentLookup = std::function<const char*(const char*)>;

// This process's environment, read when asked.
EnvironmentLookup processEnvironment();

// "POCL_CACHE_DIR is set but empty; ..." where it is, which PoCL (3.1) answers by aborting
// the process as it loads; nullopt otherwise. Checked before any OpenCL call.
std::optional<std::string> poclCacheVariableProblem(const EnvironmentLookup& environment);

// Whether PoCL keeps the kernels it builds: unless POCL_KERNEL_CACHE is set to a value
// not starting with "1".
bool poclKeepsKernels(const EnvironmentLookup& environment);

// Where PoCL (3.x, on Linux) keeps its kernel cache: POCL_CACHE_DIR as it is when set,
// else $XDG_CACHE_HOME/pocl/kcache when that is set and not empty, else
// $HOME/.cache/pocl/kcache, else /tmp/pocl/kcache; "uncached" in place of "kcache" when
// POCL_KERNEL_CACHE is set to a value not starting with "1".
std::filesystem::path poclCacheFolder(const EnvironmentLookup& environment);

// Why no file can be made in `folder`, or nullopt when one can. It tries for real: it
// creates the folder (as PoCL would) and a temporary file in it, which it removes at once;
// access(W_OK) is not enough, since root passes it for folders nobody can write to (/proc).
std::optional<std::string> folderWriteProblem(const std::filesystem::path& folder);

// "PoCL's kernel cache folder "F" is not writable (REASON); set POCL_CACHE_DIR to a
// writable folder" for this process's environment, or nullopt when it is writable.
std::optional<std::string> poclCacheProblem();

} // namespace rc
