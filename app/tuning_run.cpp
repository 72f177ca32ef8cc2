#include "app/tuning_run.h"

#include "app/continue_signals.h"
#include "app/render_setup.h"
#include "host/errors.h"
#include "host/opencl/cache_folder.h"

namespace rc {

void runTuneOnly(const CommandLine& options, std::ostream& log)
{
    ContinueSignals continues; // before OpenCL starts its threads
    const RenderSetup setup = renderSetupFor(options);
    const RenderDevice device =
        renderDeviceFor(options, setup, log, [&continues] { return continues.count(); });
    if (device.tuning->nothing_ran)
        throw RuntimeFailure("launch tuning found no candidate that builds and runs here");
    if (!device.tuning->completed)
        throw RuntimeFailure("launch tuning gave up: one candidate's frames were paused more "
                             "than " +
                             std::to_string(kMaxRetimedFrames) + " times");
    if (!device.tuning->stored)
        throw RuntimeFailure("the launch tuning's choice could not be written into the cache "
                             "folder's " + std::string(kLaunchSubfolder) + " folder");
}

} // namespace rc
