#include "viewer/background_tuning.h"

#include <ostream>
#include <sstream>

namespace rc {

namespace {

constexpr const char* kTuningLine = "raycaster: launch tuning:";
constexpr const char* kErrorLine = "raycaster: error:";

std::vector<std::string> tuneOnlyWords(const CommandLine& options)
{
    std::vector<std::string> words = options.words;
    words.emplace_back("--tune-only");
    return words;
}

} // namespace

bool wantsBackgroundTuning(const CommandLine& options, const Renderer& renderer)
{
    return !options.no_tune && !options.tune && options.lanes == 0 &&
           renderer.laneSource() == LaneSource::Guessed && !renderer.cacheFolder().empty();
}

BackgroundTuning::BackgroundTuning(const std::filesystem::path& program, const CommandLine& options,
                                   std::ostream& log)
    : process_(program, tuneOnlyWords(options)), log_(log)
{
    log_ << "raycaster: tuning the launch shape in the background (process " << process_.pid()
         << ", paused while the window renders; --no-tune to skip)" << std::endl;
}

void BackgroundTuning::pauseForFrame()
{
    process_.pause();
}

std::optional<ProcessExit> BackgroundTuning::tend(Clock::time_point last_frame)
{
    if (process_.paused() && Clock::now() - last_frame >= kResumeAfterIdle)
        process_.resume();
    std::optional<ProcessExit> exit = process_.poll();
    if (exit)
        logResult(*exit);
    return exit;
}

// Its tuning line, or on failure its error lines, each as the window's own.
void BackgroundTuning::logResult(const ProcessExit& exit) const
{
    std::istringstream lines(exit.output);
    std::string line;
    while (std::getline(lines, line))
        if (line.rfind(exit.status == 0 ? kTuningLine : kErrorLine, 0) == 0)
            log_ << "raycaster: background " << line.substr(line.find(' ') + 1) << std::endl;
    if (exit.status != 0)
        log_ << "raycaster: background launch tuning ended with status " << exit.status
             << "; nothing was kept" << std::endl;
}

} // namespace rc
