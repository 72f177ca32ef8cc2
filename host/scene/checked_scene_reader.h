// Reading a scene file with nlohmann's parser and every refusal spelled out: the file, the
// JSON path, the value as written and what is allowed. The slow road (host/scene/
// scene_file.cpp takes it only where the fast reader refuses), and the one that words
// each message.
#pragma once

#include "host/scene/scene_file.h"

#include <string>

namespace rc {

// Parses `text` (the content of `origin`) strictly (host/scene/strict_json.h) and reads the
// schema (host/scene/scene_schema.h); the values' ranges are not checked. Throws UsageError.
SceneFile readSceneChecked(const std::string& text, const std::string& origin);

// Parses `text` as a scene file's "camera" object alone (--camera), its fields named
// "camera.eye" and so on; the values' ranges are not checked. Throws UsageError.
Camera readCameraChecked(const std::string& text, const std::string& origin);

} // namespace rc
