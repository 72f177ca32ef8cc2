#include "host/opencl/cache_entry.h"

#include "host/bounded_file.h"
#include "host/message_text.h"

#include <cstring>

namespace rc {

namespace {

// Why a refused entry was not read, or "" for one that is simply not there.
std::string problemOf(const BoundedFile& file, std::size_t limit)
{
    switch (file.refusal) {
    case FileRefusal::None:
    case FileRefusal::Missing:
        return "";
    case FileRefusal::Link:
        return "it is a symbolic link";
    case FileRefusal::Folder:
    case FileRefusal::NotRegular:
        return "it is not a regular file";
    case FileRefusal::TooLarge:
        return "it is " + (file.size > limit ? std::to_string(file.size) : "over " + std::to_string(limit)) +
               " bytes; allowed: at most " + std::to_string(limit);
    case FileRefusal::Unreadable:
        break;
    }
    return std::strerror(file.error);
}

} // namespace

CacheEntryRead readCacheEntry(const std::filesystem::path& path, std::size_t limit)
{
    BoundedFile file = readBoundedFile(path, limit, Links::Refuse);
    return {std::move(file.bytes), problemOf(file, limit)};
}

std::string cacheEntryNote(const std::filesystem::path& path, const std::string& problem)
{
    return "note: cache entry " + quotedPath(path.string()) + " is not used (" + problem + ")";
}

} // namespace rc
