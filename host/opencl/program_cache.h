// Built OpenCL programs kept on disk (CL_PROGRAM_BINARIES), so that a later start on the
// same device, driver and build options skips the compiler: a compile every start on
// Intel's CPU runtime, which keeps nothing itself (docs/performance.md, *Start-up*). PoCL
// and Mesa keep caches of their own; this one is used for every device but PoCL
// (programCacheKeeps in host/opencl/program.h says why).
//
// Each entry is one file, named by a stable hash of its key and holding the key itself,
// so a hash collision or a foreign file is a miss, never a wrong program. Files are
// written to a temporary name and renamed, so an interrupted run leaves no partial entry.
// The folder holds at most kMaxCachedPrograms entries and kMaxCachedProgramBytes in all,
// the least recently used removed first. The count is sized for every variant a user's
// scenes build on a few devices (each light count, depth, lane count and precision mode is
// a program of its own), since a dropped program costs a full compile when it comes back
// (docs/performance.md, *CI time*).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rc {

inline constexpr std::size_t kMaxCachedPrograms = 512;
inline constexpr std::size_t kMaxProgramBytes = std::size_t(64) << 20;
inline constexpr std::uintmax_t kMaxCachedProgramBytes = std::uintmax_t(512) << 20;

// How much the folder may hold: entries, and bytes of their files together.
struct ProgramCacheLimits {
    std::size_t entries = kMaxCachedPrograms;
    std::uintmax_t bytes = kMaxCachedProgramBytes;
};

using ProgramBinary = std::vector<unsigned char>;

class ProgramCache {
public:
    ProgramCache() = default; // keeps nothing
    explicit ProgramCache(std::filesystem::path folder, ProgramCacheLimits limits = {});

    bool enabled() const { return !folder_.empty(); }

    // The binary stored under exactly `key`, or nullopt. Where an entry is there but is no
    // small regular file (host/opencl/cache_entry.h), `note` (if given) says so.
    std::optional<ProgramBinary> load(const std::string& key, std::string* note = nullptr) const;

    // Stores `binary` under `key`; false (and nothing left behind) where it cannot.
    bool store(const std::string& key, const ProgramBinary& binary) const;

    std::filesystem::path entryPath(const std::string& key) const;

private:
    // Removes the least recently used entries but `stored` until the folder is within its limits.
    void evictLeastRecentlyUsed(const std::filesystem::path& stored) const;

    std::filesystem::path folder_; // <cache folder>/programs; empty: keeps nothing
    ProgramCacheLimits limits_;
};

} // namespace rc
