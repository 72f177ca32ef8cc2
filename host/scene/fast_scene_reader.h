// Reading a scene file with simdjson: much faster than nlohmann's parser on a large file
// (docs/performance.md, *Start-up*), and no messages. It accepts only what the
// checked reader (host/scene/checked_scene_reader.h) accepts, and reads it as the same
// scene; anything else, including what the checked reader would accept but simdjson
// refuses (a byte-order mark, an integer beyond 64 bits), is left to the checked reader.
#pragma once

#include "host/scene/scene_file.h"

#include <optional>
#include <string>

namespace rc {

// The scene file in `text`, or nothing where it is not valid JSON, repeats a key, or
// breaks the schema (host/scene/scene_schema.h). The values' ranges are not checked.
std::optional<SceneFile> readSceneFast(const std::string& text);

} // namespace rc
