#include "host/opencl/cache_folder.h"

#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rc {

namespace {
constexpr const char* kOwnFolder = "raycaster";
}

fs::path cacheFolder(const EnvironmentLookup& environment)
{
    const char* xdg_cache_home = environment("XDG_CACHE_HOME");
    if (xdg_cache_home && xdg_cache_home[0] != '\0')
        return fs::path(xdg_cache_home) / kOwnFolder;
    const char* home = environment("HOME");
    if (home && home[0] != '\0')
        return fs::path(home) / ".cache" / kOwnFolder;
    return {};
}

fs::path processCacheFolder()
{
    return cacheFolder(processEnvironment());
}

UsableCacheFolder usableCacheFolder()
{
    const fs::path folder = processCacheFolder();
    if (folder.empty())
        return {};
    if (const auto problem = folderWriteProblem(folder))
        return {{},
                "note: cache folder \"" + folder.string() + "\" is not writable (" + *problem +
                    "); kernels are built, and launch shapes chosen, afresh each run"};
    return {folder, ""};
}

bool writeCacheEntry(const fs::path& entry, std::initializer_list<std::string_view> parts)
{
    std::error_code error;
    fs::create_directories(entry.parent_path(), error);
    if (error)
        return false;
    // A name of its own for each writer (threads, or processes of the same pid in two
    // containers sharing a home), so no two writers ever share a temporary file.
    std::string name = entry.string() + kPartialEntryMark + "XXXXXX";
    const int made = ::mkstemp(name.data());
    if (made < 0)
        return false;
    ::close(made);
    const fs::path partial = name;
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
    fs::rename(partial, entry, error);
    if (error) {
        fs::remove(partial, error);
        return false;
    }
    return true;
}

} // namespace rc
