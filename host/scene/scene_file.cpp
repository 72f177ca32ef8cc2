#include "host/scene/scene_file.h"

#include "host/bounded_file.h"
#include "host/errors.h"
#include "host/message_text.h"
#include "host/scene/checked_scene_reader.h"
#include "host/scene/fast_scene_reader.h"
#include "host/scene/strict_json.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <utility>

namespace rc {

namespace {

// A read that cannot block or grow without bound (host/bounded_file.h): only regular
// files, at most kMaxSceneFileBytes.
std::string readJsonFile(const std::filesystem::path& path, const std::string& flag)
{
    const std::string name = flag + " " + shownPath(path.string());
    BoundedFile file = readBoundedFile(path, kMaxSceneFileBytes, Links::Follow);
    const std::string bound =
        "; allowed: at most " + std::to_string(kMaxSceneFileBytes) + " (64 MiB)";
    switch (file.refusal) {
    case FileRefusal::None:
        break;
    case FileRefusal::Folder:
        throw UsageError(name + " is a folder; allowed: a JSON file");
    case FileRefusal::NotRegular:
        throw UsageError(
            name + " is not a regular file (a FIFO, socket or device); allowed: " + "a JSON file");
    case FileRefusal::TooLarge:
        if (file.size > kMaxSceneFileBytes)
            throw UsageError(name + " is " + std::to_string(file.size) + " bytes" + bound);
        throw UsageError(name + " is over " + std::to_string(kMaxSceneFileBytes) + " bytes" +
                         bound); // it grew while read
    case FileRefusal::Missing:
    case FileRefusal::Link:
    case FileRefusal::Unreadable:
        throw UsageError(name + " cannot be read: " + std::strerror(file.error));
    }
    return std::move(*file.bytes);
}

} // namespace

SceneFile parseSceneFile(const std::string& text, const std::string& origin)
{
    std::optional<SceneFile> file = readSceneFast(text);
    if (!file) // refused, or beyond simdjson: the checked reader accepts it or says why
        file = readSceneChecked(text, origin);
    try {
        validateScene(file->scene, origin);
    } catch (const UsageError&) {
        // A refused 0 may have been written as 1e-400: read the literals again to say so.
        const UnderflowedLiterals underflowed = underflowedLiterals(text);
        if (!underflowed.empty())
            validateScene(file->scene, origin, &underflowed);
        throw;
    }
    return std::move(*file);
}

SceneFile loadSceneFile(const std::filesystem::path& path)
{
    return parseSceneFile(readJsonFile(path, "--scene"), shownPath(path.string()));
}

Camera loadCameraArgument(const std::string& value)
{
    const std::size_t first = value.find_first_not_of(" \t\n\r");
    const bool inline_json = first != std::string::npos && value[first] == '{';
    const std::string origin = inline_json ? "--camera" : "--camera " + shownPath(value);
    const Camera camera =
        readCameraChecked(inline_json ? value : readJsonFile(value, "--camera"), origin);
    validateCamera(camera, origin);
    return camera;
}

} // namespace rc
