// Reading a whole file that must be a regular file of bounded size: never blocking on a
// FIFO (opened O_NONBLOCK), never reading a device without end (judged by fstat first),
// never past the bound, and to its real end (a procfs file says 0 bytes and has content).
// Scene files and the cache's entries are read this way; each caller words its refusals.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace rc {

enum class FileRefusal {
    None,
    Missing,    // no such file
    Link,       // a symbolic link, where links are not followed
    Folder,     // a folder
    NotRegular, // a FIFO, socket or device
    TooLarge,   // over the bound: `size` is fstat's, or at most the bound if it grew while read
    Unreadable, // any other failure: `error` is its errno
};

enum class Links { Follow, Refuse };

struct BoundedFile {
    std::optional<std::string> bytes; // the whole file; nullopt where refused
    FileRefusal refusal = FileRefusal::None;
    std::uintmax_t size = 0;
    int error = 0;
};

BoundedFile readBoundedFile(const std::filesystem::path& path, std::size_t limit, Links links);

} // namespace rc
