// The window's title: what runs where, how fast, and sphere 1's current material.
#pragma once

#include "viewer/drag_mapping.h"

#include <string>

namespace rc {

inline constexpr const char* kWindowTitlePrefix = "raycaster";

// "raycaster — <device> — 3.21 ms — ksm 1.00 ksp 150"
std::string windowTitle(const std::string& device_name, double frame_ms, MaterialValues material);

// Shown until the first frame is there (the program may still be building).
std::string startingWindowTitle(const std::string& device_name);

// ksp with as many decimals as matter at its size: 150, 20.5, 1.25.
std::string formatKsp(double ksp);

} // namespace rc
