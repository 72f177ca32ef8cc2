// raycaster: parse the command line, run the window or the headless renderer, and turn
// every failure into one message and an exit status. The only catch site.
#include "app/command_line.h"
#include "app/headless_run.h"
#include "app/tuning_run.h"
#include "host/errors.h"
#include "host/image/signal_cleanup.h"
#include "host/opencl/device.h"
#include "host/opencl/opencl.h"
#include "host/opencl/pocl_threads.h"
#include "viewer/viewer.h"

#include <csignal>
#include <iostream>
#include <new>

int main(int argc, char** argv)
{
    rc::installSignalCleanup();       // Ctrl-C during a write must not leave its temporary file
    // A closed pipe on stdout is a failed write with a message (app/headless_run.cpp), not a
    // silent death after the image is written.
    std::signal(SIGPIPE, SIG_IGN);
    rc::pinPoclThreadsUnlessChosen(); // before any OpenCL call
    try {
        const rc::ParsedCommandLine parsed = rc::parseCommandLine(argc, argv, std::cout);
        if (parsed.exit_now)
            return *parsed.exit_now;
        const rc::CommandLine& options = parsed.options;
        if (options.list_devices) {
            std::cout << rc::listDevices();
            return rc::kExitOk;
        }
        if (options.tune_only)
            rc::runTuneOnly(options, std::cerr);
        else if (options.headless)
            rc::runHeadless(options, std::cout, std::cerr);
        else
            rc::runViewer(options, std::cout, std::cerr);
        return rc::kExitOk;
    } catch (const rc::UsageError& e) {
        std::cerr << "raycaster: error: " << e.what()
                  << "\nRun with --help for more information.\n";
        return rc::kExitUsage;
    } catch (const rc::RuntimeFailure& e) {
        std::cerr << "raycaster: error: " << e.what() << "\n";
    } catch (const cl::Error& e) {
        std::cerr << "raycaster: error: " << rc::describeClError(e) << "\n";
    } catch (const std::bad_alloc&) {
        std::cerr << "raycaster: error: out of host memory\n";
    } catch (const std::exception& e) {
        std::cerr << "raycaster: error: " << e.what() << "\n";
    }
    return rc::kExitRuntimeFailure;
}
