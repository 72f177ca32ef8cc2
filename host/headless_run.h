// `raycaster --headless`: render frames, report their time, write the last one.
#pragma once

#include "host/command_line.h"
#include "host/scene.h"

#include <iosfwd>

namespace rc {

// The scene the command line asks for: the AS4 scene with --ksm/--ksp applied.
Scene sceneFor(const CommandLine& options);

// Logs the device and timings to `log`, the written path to `out`. Throws UsageError /
// RuntimeFailure; writes nothing unless every frame rendered.
void runHeadless(const CommandLine& options, std::ostream& out, std::ostream& log);

} // namespace rc
