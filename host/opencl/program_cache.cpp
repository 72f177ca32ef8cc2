#include "host/opencl/program_cache.h"

#include "host/opencl/cache_entry.h"
#include "host/opencl/cache_folder.h"
#include "host/opencl/stable_hash.h"

#include <algorithm>
#include <cstdint>

namespace fs = std::filesystem;

namespace rc {

namespace {

constexpr const char* kEntrySuffix = ".clbin";
constexpr const char* kMagic = "raycaster-program-1\n";

// The first lines of an entry: the format, the key and the binary's own hash, so that a
// damaged or truncated file is a miss before any driver sees it (rusticl aborts the
// process on a malformed binary).
std::string entryHeader(const std::string& key, std::string_view binary)
{
    return kMagic + key + '\n' + stableHashHex(binary) + '\n';
}

} // namespace

ProgramCache::ProgramCache(fs::path folder)
    : folder_(folder.empty() ? fs::path() : folder / kProgramsSubfolder)
{
}

fs::path ProgramCache::entryPath(const std::string& key) const
{
    return folder_ / (stableHashHex(key) + kEntrySuffix);
}

std::optional<ProgramBinary> ProgramCache::load(const std::string& key, std::string* note) const
{
    if (!enabled())
        return std::nullopt;
    const fs::path entry = entryPath(key);
    const std::size_t header_size = entryHeader(key, {}).size();
    const CacheEntryRead read = readCacheEntry(entry, header_size + kMaxProgramBytes);
    if (!read.problem.empty() && note)
        *note = cacheEntryNote(entry, read.problem);
    const auto& bytes = read.bytes;
    if (!bytes || bytes->size() <= header_size)
        return std::nullopt;
    const std::string_view binary = std::string_view(*bytes).substr(header_size);
    if (bytes->compare(0, header_size, entryHeader(key, binary)) != 0)
        return std::nullopt;
    std::error_code error; // a hit counts as a use: eviction removes the least recently used
    fs::last_write_time(entry, fs::file_time_type::clock::now(), error);
    return ProgramBinary(binary.begin(), binary.end());
}

bool ProgramCache::store(const std::string& key, const ProgramBinary& binary) const
{
    if (!enabled() || binary.empty() || binary.size() > kMaxProgramBytes)
        return false;
    const std::string_view bytes(reinterpret_cast<const char*>(binary.data()), binary.size());
    if (!writeCacheEntry(entryPath(key), {entryHeader(key, bytes), bytes}))
        return false;
    evictOldest();
    return true;
}

void ProgramCache::evictOldest() const
{
    sweepAbandonedPartials(folder_);
    std::vector<std::pair<fs::file_time_type, fs::path>> entries;
    std::error_code error;
    // increment(error), not a range-for, whose ++ throws on a failed readdir
    for (fs::directory_iterator file(folder_, error), end; !error && file != end;
         file.increment(error)) {
        std::error_code ignored;
        const fs::path path = file->path();
        if (path.extension() == kEntrySuffix)
            entries.emplace_back(file->last_write_time(ignored), path);
    }
    if (entries.size() <= kMaxCachedPrograms)
        return;
    std::sort(entries.begin(), entries.end());
    for (std::size_t i = 0; i + kMaxCachedPrograms < entries.size(); ++i)
        fs::remove(entries[i].second, error);
}

} // namespace rc
