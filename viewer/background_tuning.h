// The window's launch tuning on first use of a device and kernel build: raycaster
// --tune-only with the window's own flags, run in the background at the lowest priority,
// stopped while the window renders and until it has been idle for kResumeAfterIdle, and
// ended when the window closes. Its choice lands in the launch cache, where the window (and
// every later run) picks it up. So a cold start pays nothing for it, and a warm one, with
// the choice already kept, starts no tuning at all.
#pragma once

#include "app/background_process.h"
#include "app/command_line.h"
#include "host/render/renderer.h"

#include <chrono>
#include <iosfwd>
#include <memory>
#include <optional>

namespace rc {

inline constexpr std::chrono::milliseconds kResumeAfterIdle{250};
// How often the window looks at a tuning in progress (to resume it, or to take its result).
inline constexpr double kTuningPollSeconds = 0.1;

// Whether the window should tune: nothing measured for `renderer` yet, lanes not asked,
// --tune (done before the window) and --no-tune not given, and a cache folder to keep it.
bool wantsBackgroundTuning(const CommandLine& options, const Renderer& renderer);

class BackgroundTuning {
public:
    using Clock = std::chrono::steady_clock;

    // Starts `program` (this program) with `options.words` and --tune-only; logs its pid.
    BackgroundTuning(const std::filesystem::path& program, const CommandLine& options,
                     std::ostream& log);

    void pauseForFrame(); // the window is about to render
    // Resumes the tuning once the window has been idle long enough since `last_frame`; returns
    // its exit once it has ended, after logging its result.
    std::optional<ProcessExit> tend(Clock::time_point last_frame);

private:
    void logResult(const ProcessExit& exit) const;

    BackgroundProcess process_;
    std::ostream& log_;
};

} // namespace rc
