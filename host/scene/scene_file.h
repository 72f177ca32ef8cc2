// Scene files: the JSON schema of host/scene/scene_schema.h, read strictly (unknown keys
// are errors, every number finite) with messages that name the file, the JSON path, the
// value and what is allowed.
#pragma once

#include "host/scene/scene.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace rc {

struct SceneFile {
    Scene scene;
    std::optional<int> width, height; // the file's "image", if it has one
};

// Parses `text` as the content of a file called `origin`: with simdjson (host/scene/
// fast_scene_reader.h), and where that refuses with nlohmann (host/scene/
// checked_scene_reader.h), which reads what simdjson cannot or words the refusal; then
// validateScene. Throws UsageError.
SceneFile parseSceneFile(const std::string& text, const std::string& origin);

// The largest scene file read (a scene of 200k lights is about 12 MB).
inline constexpr std::uintmax_t kMaxSceneFileBytes = 64u << 20; // 64 MiB

// Reads and parses `path`; a missing or unreadable file, a folder, a FIFO or device, or a
// file over kMaxSceneFileBytes is a UsageError too (the user named it). Never blocks.
SceneFile loadSceneFile(const std::filesystem::path& path);

// A camera given on its own, as a scene file's "camera" object (the viewer's `s` prints
// one): `value` is the JSON text itself where it starts with '{', else a file read as
// loadSceneFile reads one. Checked as a scene file's camera is; throws UsageError.
Camera loadCameraArgument(const std::string& value);

} // namespace rc
