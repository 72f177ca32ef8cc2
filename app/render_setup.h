// What the command line asks to render: the scene (built in or from --scene) with its
// camera replaced by --camera where given and --ksm/--ksp applied to its first sphere, and
// the image size.
#pragma once

#include "app/command_line.h"
#include "host/opencl/device.h"
#include "host/render/launch_tuning.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"

#include <iosfwd>
#include <optional>

namespace rc {

struct RenderSetup {
    Scene scene;
    int width = kAs4ImageSize;
    int height = kAs4ImageSize;
};

// Throws UsageError for a bad scene file or values.
RenderSetup renderSetupFor(const CommandLine& options);

// The device -p/-d/-t ask for and how to build for it (--precision resolved for this
// scene and size, --lanes). Logs the device, and any precision note, one line each.
// With --tune, the launch shape is measured first (logged), pausable through `pauses`.
struct RenderDevice {
    DeviceChoice choice;
    RendererOptions renderer;
    std::optional<LaunchTuning> tuning; // with --tune
};

RenderDevice renderDeviceFor(const CommandLine& options, const RenderSetup& setup,
                             std::ostream& log, const TuningPauses& pauses = {});

} // namespace rc
