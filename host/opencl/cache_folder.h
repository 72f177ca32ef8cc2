// The program's own cache folder, where built kernels and measured launch shapes are kept
// between runs: $XDG_CACHE_HOME/raycaster, else $HOME/.cache/raycaster.
//
// What it trusts, as ssh trusts its own files: a folder that is really a folder (not a
// link to one), owned by this process's user and writable by no one else, holds only what
// this user's runs wrote, so its entries are used once their checksums match. A folder
// that fails that is not used at all (one note, then everything is built afresh), and no
// entry in a trusted one is followed if it is a link or read if it is not a small regular
// file (host/opencl/cache_entry.h).
#pragma once

#include "host/opencl/pocl_cache.h"

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace rc {

// The folder for `environment`, or an empty path when neither variable is set to an
// absolute path (the XDG base directory spec ignores a relative one).
std::filesystem::path cacheFolder(const EnvironmentLookup& environment);

// The subfolders: built programs (host/opencl/program_cache.h) and measured launch
// shapes (host/render/launch_cache.h).
inline constexpr const char* kProgramsSubfolder = "programs";
inline constexpr const char* kLaunchSubfolder = "launch";

// Why `folder` is not to be trusted, or nullopt where it does not exist or is a folder, not
// a link, owned by this process's effective user and not writable by group or others.
std::optional<std::string> untrustedFolderProblem(const std::filesystem::path& folder);

// cacheFolder() of this process's environment.
std::filesystem::path processCacheFolder();

// The folder for this process's environment (made, private, where missing), or none, with
// a `note` (one line: which folder, why) when it is named but cannot be written or
// trusted, it or a subfolder: the program then builds and tunes without keeping anything.
struct UsableCacheFolder {
    std::filesystem::path folder; // empty: keep nothing
    std::string note;             // why nothing is kept, when a folder was named but is unusable
    std::string reason;           // the note's why alone: "cache folder "F" is not writable (...)"
};
UsableCacheFolder usableCacheFolder();

// What a cache file's temporary name holds before its unique suffix: a file so named and
// older than an hour belongs to a run killed while writing it.
inline constexpr const char* kPartialEntryMark = ".partial-";

// Removes `folder`'s temporary entries older than an hour (a run killed while writing).
void sweepAbandonedPartials(const std::filesystem::path& folder);

// Writes `parts` one after the other into `entry`, in `entry`'s folder (made private if needed),
// under a temporary name renamed into place, so no reader ever sees part of it. False,
// with nothing left behind, where it cannot.
bool writeCacheEntry(const std::filesystem::path& entry,
                     std::initializer_list<std::string_view> parts);

} // namespace rc
