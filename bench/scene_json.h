// Writing a scene as a scene file in the README's schema, so that
// `build/raycaster --scene FILE` renders what a generator made.
#pragma once

#include "host/scene/scene.h"

#include <filesystem>
#include <string>

namespace rc::scenes {

// The scene file's text: `image` is width x height; every number is written so that it
// reads back as the same double.
std::string sceneFileText(const Scene& scene, int width, int height);

// Writes sceneFileText to `path` atomically: into a temporary file in the same folder, then
// renamed over `path`, so a failure leaves no partial file. Throws RuntimeFailure.
void writeSceneFile(const std::filesystem::path& path, const Scene& scene, int width, int height);

} // namespace rc::scenes
