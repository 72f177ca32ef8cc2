// The raycaster's command line: flags, their ranges and defaults.
#pragma once

#include "host/image/image_limits.h"
#include "host/opencl/device.h"
#include "host/render/precision.h"
#include "host/tiles/tile_mode.h"

#include <filesystem>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rc {

inline constexpr int kMaxFrames = 100000;
// The longest a frame may take while the window's camera moves (25 frames a second), and
// the most --move-budget takes.
inline constexpr double kDefaultMoveBudgetMs = 40;
inline constexpr double kMaxMoveBudgetMs = 1e6;
// --edit's bound before the scene is read (which then bounds it by its sphere count).
inline constexpr int kMaxEditedSphere = std::numeric_limits<int>::max();
inline constexpr const char* kVersion = "0.1.0";

struct CommandLine {
    bool headless = false;
    std::optional<std::filesystem::path> output; // headless: default raycaster-NNNN.bmp
    std::optional<std::filesystem::path> scene;  // default: the built-in AS4 scene
    std::optional<std::string> camera;           // JSON text or a file: replaces the scene's camera
    std::optional<int> width;                    // default: the scene file's, else 512
    std::optional<int> height;
    std::optional<int> edit;   // the sphere (1-based) that --ksm/--ksp and the drag edit: 1
    std::optional<double> ksm; // the edited sphere's, overriding the scene's
    std::optional<double> ksp;
    int frames = 1;
    Precision precision = Precision::Precise;
    unsigned lanes = 0;     // 0: as measured by --tune (kept in the cache folder), else a guess
    bool tune = false;      // time every lane count first and keep the fastest
    bool tune_only = false; // tune (as --tune), keep the choice and render nothing
    bool no_tune = false;   // the window tunes nothing in the background
    // the window's moving frames: previews beyond it (viewer/move_preview.h); 0: all exact
    double move_budget_ms = kDefaultMoveBudgetMs;
    TileMode tiles = TileMode::Auto;
    DeviceRequest device;
    bool list_devices = false;
    std::vector<std::string> words; // argv[1..] as given: what a background tuning repeats
};

struct ParsedCommandLine {
    CommandLine options;
    std::optional<int> exit_now; // set after --help / --version have been printed
};

// Throws UsageError naming the flag, the value and the allowed range.
ParsedCommandLine parseCommandLine(int argc, const char* const* argv, std::ostream& out);

} // namespace rc
