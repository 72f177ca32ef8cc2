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
// damaged or truncated file is a miss before any driver sees it. Workaround (rusticl,
// Mesa 22.3): it aborts the process on a malformed binary.
std::string entryHeader(const std::string& key, std::string_view binary)
{
    return kMagic + key + '\n' + stableHashHex(binary) + '\n';
}

} // namespace

ProgramCache::ProgramCache(fs::path folder, ProgramCacheLimits limits)
    : folder_(folder.empty() ? fs::path() : folder / kProgramsSubfolder), limits_(limits)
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
    evictLeastRecentlyUsed(entryPath(key));
    return true;
}

void ProgramCache::evictLeastRecentlyUsed(const fs::path& stored) const
{
    sweepAbandonedPartials(folder_);
    struct Entry {
        fs::file_time_type used;
        std::uintmax_t bytes;
        fs::path path;
    };
    std::vector<Entry> entries;
    std::size_t kept = 0;
    std::uintmax_t total = 0;
    std::error_code error;
    // increment(error), not a range-for, whose ++ throws on a failed readdir
    for (fs::directory_iterator file(folder_, error), end; !error && file != end;
         file.increment(error)) {
        std::error_code ignored;
        const fs::path path = file->path();
        if (path.extension() != kEntrySuffix)
            continue;
        const std::uintmax_t bytes = file->file_size(ignored);
        const std::uintmax_t counted = ignored ? 0 : bytes;
        ++kept;
        total += counted;
        // the entry just stored stays whatever its size (at most kMaxProgramBytes) or time
        // (the file system's clock may be coarser than the one a load sets a use by)
        if (path != stored)
            entries.push_back({file->last_write_time(ignored), counted, path});
    }
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return a.used < b.used; });
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (kept <= limits_.entries && total <= limits_.bytes)
            break;
        fs::remove(entries[i].path, error);
        --kept;
        total -= entries[i].bytes;
    }
}

} // namespace rc
