#include "app/command_line.h"

#include "host/errors.h"
#include "host/message_text.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>

namespace rc {

namespace {

constexpr int kDecimal = 10;
constexpr long kMaxDeviceIndex = 1000;

// `text` as a decimal number: an optional sign, digits with an optional point and
// exponent, nothing before or after (no spaces, no hex floats such as 0x1p4, which
// CLI11's strtod-based conversion takes). "inf", "nan" and numbers beyond double's range
// (as infinity) read, for the range check to refuse.
std::optional<double> decimalNumber(const std::string& text)
{
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+')
        ++first; // from_chars takes '-' but not '+'
    double value = 0;
    const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
    if (first == last || end != last ||
        (error != std::errc() && error != std::errc::result_out_of_range))
        return std::nullopt;
    if (error == std::errc::result_out_of_range)
        return std::numeric_limits<double>::infinity();
    return value;
}

// CLI11's Range lets NaN through (every comparison with NaN is false), so finite
// numbers get a validator of their own, with the one decimal grammar for every number.
CLI::Validator finiteWithin(double low, double high, const std::string& allowed)
{
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<double> parsed = decimalNumber(text);
            if (!parsed)
                return "value " + quotedEscaped(text) + " is not a number; allowed: " + allowed;
            const double value = *parsed;
            if (!std::isfinite(value) || value < low || value > high)
                return "value " + quotedEscaped(text) + " is out of range; allowed: " + allowed;
            return {};
        },
        allowed);
}

// `text` as a decimal integer: an optional sign and digits only. CLI11's own conversion
// reads 0512 as octal and 0x10 as hex, which no user of --width means.
std::optional<long long> decimalInteger(const std::string& text)
{
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+')
        ++first; // from_chars takes '-' but not '+'
    long long value = 0;
    const auto [end, error] = std::from_chars(first, last, value, kDecimal);
    if (first == last || error != std::errc() || end != last)
        return std::nullopt;
    return value;
}

// Passes the integer on in plain decimal, so CLI11's conversion cannot reinterpret it.
CLI::Validator intWithin(long low, long high)
{
    const std::string allowed =
        "a decimal integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<long long> value = decimalInteger(text);
            if (!value || *value < low || *value > high)
                return "value " + quotedEscaped(text) + " is not allowed; allowed: " + allowed;
            text = std::to_string(*value);
            return {};
        },
        allowed);
}

// One of `members`, written in decimal; `allowed` says what they are.
CLI::Validator decimalMemberOf(const std::set<long long>& members, const std::string& allowed)
{
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<long long> value = decimalInteger(text);
            if (!value || members.count(*value) == 0)
                return "value " + quotedEscaped(text) + " is not allowed; allowed: " + allowed;
            text = std::to_string(*value);
            return {};
        },
        allowed);
}

// Workaround (CLI11 2.1.2): it takes the word after "--scene=" (nothing after the '=') as
// the flag's value.
void refuseEmptyValues(int argc, const char* const* argv)
{
    for (int i = 1; i < argc; ++i) {
        const std::string word = argv[i];
        if (word == "--")
            return;
        const auto equals = word.find('=');
        if (word.rfind("--", 0) == 0 && equals == word.size() - 1)
            throw UsageError(quotedEscaped(word) +
                             " has an empty value; allowed: " + quotedEscaped(word + "VALUE") +
                             " or " + quotedEscaped(word.substr(0, equals) + " VALUE"));
    }
}

// "unexpected argument(s): "a", "b"", in the order given, each quoted and escaped (CLI11's
// own message lists them last first, raw).
std::string unexpectedArguments(const std::vector<std::string>& words)
{
    std::string message = words.size() == 1 ? "unexpected argument: " : "unexpected arguments: ";
    for (std::size_t i = 0; i < words.size(); ++i)
        message += (i ? ", " : "") + quotedEscaped(words[i]);
    return message;
}

// A word from `names` (any case); the message lists them all.
template <class T> CLI::Validator oneOf(const std::map<std::string, T>& names)
{
    std::string allowed;
    for (const auto& [name, value] : names)
        allowed += (allowed.empty() ? "" : ", ") + name;
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            std::string lower = CLI::detail::to_lower(text);
            if (names.count(lower) == 0)
                return "value " + quotedEscaped(text) + " is not allowed; allowed: " + allowed;
            text = lower;
            return {};
        },
        allowed);
}

const std::map<std::string, DeviceKind> kDeviceKinds{
    {"cpu", DeviceKind::Cpu}, {"gpu", DeviceKind::Gpu}, {"all", DeviceKind::All}};

const std::map<std::string, Precision> kPrecisions{{"precise", Precision::Precise},
                                                   {"fast", Precision::Fast},
                                                   {"double", Precision::Double},
                                                   {"float-float", Precision::FloatFloat}};

const std::map<std::string, TileMode> kTileModes{
    {"auto", TileMode::Auto}, {"on", TileMode::Always}, {"off", TileMode::Never}};

// What CLI11 fills in before it is turned into a CommandLine.
struct RawWords {
    std::optional<unsigned> platform, device;
    std::optional<std::string> kind;
    std::string precision = "precise";
    std::string tiles = "auto";
};

void addOptions(CLI::App& app, CommandLine& o, RawWords& raw)
{
    app.add_flag("--headless", o.headless, "render without a window and write an image file");
    app.add_option("-o,--output", o.output,
                   "image to write with --headless (.bmp or .png); default raycaster-NNNN.bmp, "
                   "the first free number");
    app.add_option("--scene", o.scene,
                   "scene file (JSON, see scenes/as4.json); default: the "
                   "built-in AS4 scene");
    app.add_option("--camera", o.camera,
                   "the camera instead of the scene's: a scene file's \"camera\" object, as "
                   "JSON text or a file (in the window, s prints the current one)");
    app.add_option("--width", o.width, "image width in pixels (default: the scene's, 512)")
        ->transform(intWithin(1, kMaxImageSide));
    app.add_option("--height", o.height, "image height in pixels (default: the scene's, 512)")
        ->transform(intWithin(1, kMaxImageSide));
    app.add_option("--edit", o.edit,
                   "the sphere (1 to the scene's count, in its file's order) that --ksm, --ksp "
                   "and the window's right-drag edit (default: 1; in the window a left click "
                   "picks another)")
        ->transform(intWithin(1, kMaxEditedSphere));
    app.add_option("--ksm", o.ksm, "the edited sphere's metalness (default: the scene's, 1)")
        ->check(finiteWithin(0, 1, "a finite number in [0, 1]"));
    app.add_option("--ksp", o.ksp, "the edited sphere's Phong exponent (default: the scene's, 150)")
        ->check(finiteWithin(0, HUGE_VAL, "a finite number >= 0"));
    app.add_option("--frames", o.frames,
                   "render N times (kernel + read-back each), write the last, print the median "
                   "ms per frame")
        ->transform(intWithin(1, kMaxFrames))
        ->capture_default_str();
    app.add_option("--precision", raw.precision,
                   "precise: float, and the spheres beyond float in fp64 or float-float; "
                   "fast: the textbook roots, fewer Newton steps; double: fp64 throughout; "
                   "float-float: every sphere in float-float")
        ->transform(oneOf(kPrecisions))
        ->capture_default_str();
    app.add_option("--tiles", raw.tiles,
                   "per-tile sphere lists: auto (where they cut the work), on, or off (every "
                   "sphere at every pixel)")
        ->transform(oneOf(kTileModes))
        ->capture_default_str();
    app.add_option("--lanes", o.lanes,
                   "pixels per work-item (1, 2, 4, 8, 16); 0 = the count tuning measured "
                   "fastest on this device, else 16 on a CPU and the preferred vector width "
                   "on a GPU")
        ->transform(
            decimalMemberOf({0, 1, 2, 4, 8, 16}, "0 (measured, else a guess), 1, 2, 4, 8 or 16"))
        ->capture_default_str();
    app.add_flag("--tune", o.tune,
                 "first time every lane count on the device at this size, then work-group "
                 "shapes, and keep the fastest for later runs of this device and kernel build "
                 "(in $XDG_CACHE_HOME/raycaster)");
    app.add_flag("--tune-only", o.tune_only,
                 "tune as --tune for the device, scene and size the other flags name, keep the "
                 "choice, and render nothing (the window does this in the background on first "
                 "use)");
    app.add_flag("--no-tune", o.no_tune,
                 "in the window, tune nothing in the background (it otherwise does, once per "
                 "device and kernel build, while the window is idle)");
    app.add_option("--move-budget", o.move_budget_ms,
                   "in the window, the longest a frame may take while the camera moves, in "
                   "ms: a view whose whole frame takes longer shows its moving frames at a "
                   "fraction of the size, then the exact frame once the camera rests; 0: "
                   "every frame exact")
        ->check(finiteWithin(0, kMaxMoveBudgetMs, "a number of milliseconds in [0, 1000000]"))
        ->capture_default_str();
    app.add_option("-p,--platform", raw.platform, "OpenCL platform index (see --list-devices)")
        ->transform(intWithin(0, kMaxDeviceIndex));
    app.add_option("-d,--device", raw.device,
                   "device index within the platform, among devices of -t")
        ->transform(intWithin(0, kMaxDeviceIndex));
    app.add_option("-t,--type", raw.kind,
                   "device type: cpu, gpu or all (default: first GPU, else CPU)")
        ->transform(oneOf(kDeviceKinds));
    app.add_flag("--list-devices", o.list_devices, "list OpenCL platforms and devices, then exit");
    app.set_version_flag("--version", std::string("raycaster ") + kVersion);
}

} // namespace

ParsedCommandLine parseCommandLine(int argc, const char* const* argv, std::ostream& out)
{
    ParsedCommandLine parsed;
    CommandLine& o = parsed.options;
    CLI::App app{
        "raycaster: the CS184 AS4 scene, raycast and Phong-shaded by an OpenCL kernel.\n"
        "Window: right-drag changes the edited sphere (x: ksm, y: ksp), sphere 1 or --edit's;\n"
        "a left click on a sphere makes it the edited one; left-drag orbits, middle- or\n"
        "shift+left-drag pans, the wheel dollies, the arrows and Page Up/Down move, r returns\n"
        "to the starting camera; s saves a BMP and prints the flags that --headless renders\n"
        "it again with; Esc/q quit.",
        "raycaster"};
    RawWords raw;
    addOptions(app, o, raw);
    refuseEmptyValues(argc, argv);
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) { // --help, --version
        std::ostringstream err;
        parsed.exit_now = app.exit(e, out, err);
        return parsed;
    } catch (const CLI::ExtrasError&) {
        throw UsageError(unexpectedArguments(app.remaining()));
    } catch (const CLI::ParseError& e) {
        throw UsageError(withControlsEscaped(e.what()));
    }
    o.device.platform = raw.platform;
    o.device.device = raw.device;
    o.device.kind = raw.kind ? kDeviceKinds.at(*raw.kind) : DeviceKind::Default;
    o.precision = kPrecisions.at(raw.precision);
    o.tiles = kTileModes.at(raw.tiles);
    if (o.output && !o.headless)
        throw UsageError("--output needs --headless (in the window, press s to save)");
    if (o.tune_only && (o.output || o.frames != 1))
        throw UsageError("--tune-only renders nothing: drop --output and --frames");
    if (o.frames != 1 && !o.headless)
        throw UsageError("--frames needs --headless");
    if (o.no_tune && (o.tune || o.tune_only))
        throw UsageError("--no-tune contradicts --tune and --tune-only: give one of them");
    o.tune = o.tune || o.tune_only;
    o.words.assign(argv + std::min(argc, 1), argv + argc);
    return parsed;
}

} // namespace rc
