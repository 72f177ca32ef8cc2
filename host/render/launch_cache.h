// Measured launch shapes kept on disk, one file per device, driver and kernel build (the
// build options without RC_LANES), beside the built programs: <cache folder>/launch.
// Each file holds its key, so a hash collision is a miss. Written to a temporary name and
// renamed, like the program cache. An entry is
//     KEY
//     lanes 16
//     group 8 1        (or "group driver"; no group line: the renderer's default shape)
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/launch_shape.h"
#include "host/render/program_config.h"

#include <filesystem>
#include <optional>
#include <string>

namespace rc {

class LaunchCache {
public:
    LaunchCache() = default; // keeps nothing
    explicit LaunchCache(std::filesystem::path folder);

    // The key of `config` on `device`, whatever its lanes.
    static std::string keyFor(const cl::Device& device, const ProgramConfig& config);

    // The shape kept under `key`, or nullopt. Where an entry is there but is no small
    // regular file (host/opencl/cache_entry.h), `note` (if given) says so.
    std::optional<LaunchShape> shape(const std::string& key, std::string* note = nullptr) const;
    bool store(const std::string& key, const LaunchShape& shape) const;

private:
    std::filesystem::path entryPath(const std::string& key) const;

    std::filesystem::path folder_; // empty: keeps nothing
};

} // namespace rc
