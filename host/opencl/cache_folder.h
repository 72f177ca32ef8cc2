// The program's own cache folder, where built kernels and measured launch shapes are kept
// between runs: $XDG_CACHE_HOME/raycaster, else $HOME/.cache/raycaster.
#pragma once

#include "host/opencl/pocl_cache.h"

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace rc {

// The folder for `environment`, or an empty path when neither variable is set.
std::filesystem::path cacheFolder(const EnvironmentLookup& environment);

// cacheFolder() of this process's environment.
std::filesystem::path processCacheFolder();

// The folder for this process's environment, or nullopt, after writing `note` (one
// line: which folder, why) when it cannot be written: the program then builds and tunes
// without keeping anything.
struct UsableCacheFolder {
    std::filesystem::path folder; // empty: keep nothing
    std::string note;             // why nothing is kept, when a folder was named but is unusable
};
UsableCacheFolder usableCacheFolder();

// What a cache file's temporary name holds before its unique suffix: a file so named and
// older than an hour belongs to a run killed while writing it.
inline constexpr const char* kPartialEntryMark = ".partial-";

// Writes `parts` one after the other into `entry`, in `entry`'s folder (made if needed),
// under a temporary name renamed into place, so no reader ever sees part of it. False,
// with nothing left behind, where it cannot.
bool writeCacheEntry(const std::filesystem::path& entry,
                     std::initializer_list<std::string_view> parts);

} // namespace rc
