#include "host/render/launch_cache.h"

#include "host/opencl/cache_folder.h"
#include "host/opencl/stable_hash.h"

#include <fstream>

namespace fs = std::filesystem;

namespace rc {

namespace {
constexpr const char* kLanesWord = "lanes";
}

LaunchCache::LaunchCache(fs::path folder) : folder_(folder.empty() ? fs::path() : folder / "launch")
{
}

std::string LaunchCache::keyFor(const cl::Device& device, const ProgramConfig& config)
{
    ProgramConfig any_lanes = config;
    any_lanes.lanes = 0;
    return programCacheKey(device, buildOptions(any_lanes));
}

fs::path LaunchCache::entryPath(const std::string& key) const
{
    return folder_ / (stableHashHex(key) + ".txt");
}

std::optional<unsigned> LaunchCache::lanes(const std::string& key) const
{
    if (folder_.empty())
        return std::nullopt;
    std::ifstream in(entryPath(key));
    std::string stored_key, word;
    unsigned lanes = 0;
    if (!std::getline(in, stored_key) || stored_key != key || !(in >> word >> lanes) ||
        word != kLanesWord || !isSupportedLaneCount(lanes))
        return std::nullopt;
    return lanes;
}

bool LaunchCache::store(const std::string& key, unsigned lanes) const
{
    if (folder_.empty())
        return false;
    const std::string text = key + '\n' + kLanesWord + ' ' + std::to_string(lanes) + '\n';
    return writeCacheEntry(entryPath(key), {text});
}

} // namespace rc
