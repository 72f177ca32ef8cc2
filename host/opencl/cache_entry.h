// Reading one entry of the program's cache folder without trusting what is there: the
// folder is the user's own, but a file in it may be a link, a FIFO, a device or huge, put
// there by accident or by whoever could write there before. An entry is read only if it
// is a regular file (a link is not followed) of at most a given size; anything else is a
// miss, with a note saying what was found.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace rc {

struct CacheEntryRead {
    std::optional<std::string> bytes; // the entry; nullopt: a miss
    std::string problem; // why an entry that is there was not read; empty for a plain miss
};

// `path`'s bytes where it is a regular file of at most `limit` bytes. Never blocks on a
// FIFO, never follows a link, never reads past `limit`.
CacheEntryRead readCacheEntry(const std::filesystem::path& path, std::size_t limit);

// "note: cache entry "PATH" is not used (PROBLEM)": the line a miss of that kind logs.
std::string cacheEntryNote(const std::filesystem::path& path, const std::string& problem);

} // namespace rc
