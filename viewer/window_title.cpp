#include "viewer/window_title.h"

#include <iomanip>
#include <sstream>

namespace rc {

namespace {

constexpr const char* kSeparator = " \u2014 "; // an em dash between spaces
constexpr int kMsDecimals = 2;
constexpr int kKsmDecimals = 2;
constexpr double kKspWholeFrom = 100.0; // from here on ksp shows no decimals
constexpr double kKspOneDecimalFrom = 10.0;

std::string fixed(double value, int decimals)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << value;
    return s.str();
}

} // namespace

std::string formatKsp(double ksp)
{
    if (ksp >= kKspWholeFrom)
        return fixed(ksp, 0);
    if (ksp >= kKspOneDecimalFrom)
        return fixed(ksp, 1);
    return fixed(ksp, 2);
}

std::string windowTitle(const std::string& device_name, double frame_ms, std::size_t sphere,
                        MaterialValues material, int preview_divisor)
{
    const std::string preview =
        preview_divisor > 1 ? " (preview 1/" + std::to_string(preview_divisor) + ")" : "";
    return std::string(kWindowTitlePrefix) + kSeparator + device_name + kSeparator +
           fixed(frame_ms, kMsDecimals) + " ms" + preview + kSeparator + "sphere " +
           std::to_string(sphere) + ": ksm " + fixed(material.ksm, kKsmDecimals) + " ksp " +
           formatKsp(material.ksp);
}

std::string startingWindowTitle(const std::string& device_name)
{
    return std::string(kWindowTitlePrefix) + kSeparator + device_name + kSeparator + "starting";
}

} // namespace rc
