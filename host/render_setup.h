// What the command line asks to render: the scene (built in or from --scene) with
// --ksm/--ksp applied to its first sphere, and the image size.
#pragma once

#include "host/command_line.h"
#include "host/scene.h"

namespace rc {

struct RenderSetup {
    Scene scene;
    int width = kAs4ImageSize;
    int height = kAs4ImageSize;
};

// Throws UsageError for a bad scene file or values.
RenderSetup renderSetupFor(const CommandLine& options);

} // namespace rc
