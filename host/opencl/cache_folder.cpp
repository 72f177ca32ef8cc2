#include "host/opencl/cache_folder.h"

#include "host/message_text.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rc {

namespace {

constexpr const char* kOwnFolder = "raycaster";
constexpr mode_t kPrivateFolderMode = 0700;
// A partial file this old belongs to a run that was killed while writing it.
constexpr std::chrono::hours kAbandonedPartialAge{1};

// The variable's value where it is set to an absolute path, else nullptr.
const char* absolutePathIn(const EnvironmentLookup& environment, const char* name)
{
    const char* value = environment(name);
    return value && value[0] == '/' ? value : nullptr;
}

std::string octalMode(mode_t mode)
{
    std::ostringstream text;
    text << '0' << std::oct << (mode & 07777);
    return text.str();
}

// Makes `folder` with mode 0700 where it is missing (its parents as the umask has them).
// False where it cannot.
bool makePrivateFolder(const fs::path& folder)
{
    std::error_code error;
    if (fs::is_directory(fs::symlink_status(folder, error)))
        return true;
    fs::create_directories(folder.parent_path(), error);
    if (error)
        return false;
    return ::mkdir(folder.c_str(), kPrivateFolderMode) == 0 || errno == EEXIST;
}

} // namespace

fs::path cacheFolder(const EnvironmentLookup& environment)
{
    if (const char* xdg_cache_home = absolutePathIn(environment, "XDG_CACHE_HOME"))
        return fs::path(xdg_cache_home) / kOwnFolder;
    if (const char* home = absolutePathIn(environment, "HOME"))
        return fs::path(home) / ".cache" / kOwnFolder;
    return {};
}

fs::path processCacheFolder()
{
    return cacheFolder(processEnvironment());
}

std::optional<std::string> untrustedFolderProblem(const fs::path& folder)
{
    struct stat status {};
    if (::lstat(folder.c_str(), &status) != 0) // missing, or unreachable: for the write check to say
        return std::nullopt;
    if (S_ISLNK(status.st_mode))
        return quotedPath(folder.string()) + " is a symbolic link";
    if (!S_ISDIR(status.st_mode))
        return quotedPath(folder.string()) + " is not a folder";
    if (status.st_uid != ::geteuid())
        return quotedPath(folder.string()) + " is owned by user " +
               std::to_string(status.st_uid) + ", not by this one (" +
               std::to_string(::geteuid()) + ")";
    if (status.st_mode & (S_IWGRP | S_IWOTH))
        return quotedPath(folder.string()) + " is writable by others (mode " +
               octalMode(status.st_mode) + ")";
    return std::nullopt;
}

UsableCacheFolder usableCacheFolder()
{
    const fs::path folder = processCacheFolder();
    if (folder.empty())
        return {};
    const auto unusable = [](const std::string& reason) {
        return UsableCacheFolder{
            {},
            "note: " + reason + "; kernels are built, and launch shapes chosen, afresh each run",
            reason};
    };
    for (const fs::path& part : {folder, folder / kProgramsSubfolder, folder / kLaunchSubfolder})
        if (const auto problem = untrustedFolderProblem(part))
            return unusable("cache folder " + quotedPath(folder.string()) + " is not used: " +
                            *problem);
    makePrivateFolder(folder);
    if (const auto problem = folderWriteProblem(folder))
        return unusable("cache folder " + quotedPath(folder.string()) + " is not writable (" +
                        *problem + ")");
    return {folder, "", ""};
}

void sweepAbandonedPartials(const fs::path& folder)
{
    std::error_code error;
    const auto now = fs::file_time_type::clock::now();
    // increment(error), not a range-for, whose ++ throws on a failed readdir
    for (fs::directory_iterator file(folder, error), end; !error && file != end;
         file.increment(error)) {
        std::error_code ignored;
        const fs::path path = file->path();
        if (path.filename().string().find(kPartialEntryMark) != std::string::npos &&
            now - file->last_write_time(ignored) > kAbandonedPartialAge)
            fs::remove(path, ignored);
    }
}

bool writeCacheEntry(const fs::path& entry, std::initializer_list<std::string_view> parts)
{
    if (!makePrivateFolder(entry.parent_path()))
        return false;
    // A name of its own for each writer (threads, or processes of the same pid in two
    // containers sharing a home), so no two writers ever share a temporary file.
    std::string name = entry.string() + kPartialEntryMark + "XXXXXX";
    const int made = ::mkstemp(name.data());
    if (made < 0)
        return false;
    ::close(made);
    const fs::path partial = name;
    std::error_code error;
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        for (const std::string_view part : parts)
            out.write(part.data(), std::streamsize(part.size()));
        if (!out.flush()) {
            out.close();
            fs::remove(partial, error);
            return false;
        }
    }
    // rename replaces whatever is at `entry`, a link included, and never writes through one
    fs::rename(partial, entry, error);
    if (error) {
        fs::remove(partial, error);
        return false;
    }
    return true;
}

} // namespace rc
