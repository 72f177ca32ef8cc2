#include "host/render/launch_cache.h"

#include "host/opencl/cache_entry.h"
#include "host/opencl/cache_folder.h"
#include "host/opencl/program.h"
#include "host/opencl/stable_hash.h"

#include <charconv>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace rc {

namespace {

constexpr const char* kLanesWord = "lanes";
constexpr const char* kGroupWord = "group";
constexpr const char* kDriverWord = "driver";
// Larger than any device's work-group (the largest known is 1024 work-items): a stored
// shape beyond it is a damaged entry, not a measurement.
constexpr unsigned kMaxGroupSide = 4096;
// Far more than an entry holds (its key is the device, the driver and the build options,
// well under 1 KiB): anything larger is not an entry this program wrote.
constexpr std::size_t kMaxEntryBytes = 64 * 1024;

// Up to `most` whitespace-separated words of what is left of `in`, and one more if there is one,
// so that a damaged entry is read no further than that.
std::vector<std::string> nextWords(std::istream& in, std::size_t most)
{
    std::vector<std::string> words;
    std::string word;
    while (words.size() <= most && in >> word)
        words.push_back(word);
    return words;
}

std::optional<unsigned> groupSide(const std::string& word)
{
    unsigned side = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), side);
    if (error != std::errc() || end != word.data() + word.size() || side == 0 ||
        side > kMaxGroupSide)
        return std::nullopt;
    return side;
}

// "group W H" or "group driver" after the lanes line; nothing at all is the default shape.
// Anything else makes the entry unusable.
bool readGroup(std::istream& in, std::optional<GroupShape>& group)
{
    constexpr std::size_t kMostWords = 3;
    const std::vector<std::string> words = nextWords(in, kMostWords);
    if (words.empty())
        return true;
    if (words[0] != kGroupWord)
        return false;
    if (words.size() == 2 && words[1] == kDriverWord) {
        group = kDriversGroup;
        return true;
    }
    if (words.size() != kMostWords)
        return false;
    const auto width = groupSide(words[1]), height = groupSide(words[2]);
    if (!width || !height)
        return false;
    group = GroupShape{*width, *height};
    return true;
}

} // namespace

LaunchCache::LaunchCache(fs::path folder)
    : folder_(folder.empty() ? fs::path() : folder / kLaunchSubfolder)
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

std::optional<LaunchShape> LaunchCache::shape(const std::string& key, std::string* note) const
{
    if (folder_.empty())
        return std::nullopt;
    const fs::path entry = entryPath(key);
    const CacheEntryRead read = readCacheEntry(entry, kMaxEntryBytes);
    if (!read.problem.empty() && note)
        *note = cacheEntryNote(entry, read.problem);
    if (!read.bytes)
        return std::nullopt;
    std::istringstream in(*read.bytes);
    std::string stored_key, word;
    LaunchShape shape;
    if (!std::getline(in, stored_key) || stored_key != key || !(in >> word >> shape.lanes) ||
        word != kLanesWord || !isSupportedLaneCount(shape.lanes) || !readGroup(in, shape.group))
        return std::nullopt;
    return shape;
}

bool LaunchCache::store(const std::string& key, const LaunchShape& shape) const
{
    if (folder_.empty())
        return false;
    std::string text = key + '\n' + kLanesWord + ' ' + std::to_string(shape.lanes) + '\n';
    if (shape.group)
        text += std::string(kGroupWord) + ' ' +
                (shape.group->byDriver() ? std::string(kDriverWord)
                                         : std::to_string(shape.group->width) + ' ' +
                                               std::to_string(shape.group->height)) +
                '\n';
    sweepAbandonedPartials(folder_);
    return writeCacheEntry(entryPath(key), {text});
}

} // namespace rc
