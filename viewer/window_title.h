// The window's title: what runs where, how fast, and the edited sphere's current material.
#pragma once

#include "viewer/drag_mapping.h"

#include <cstddef>
#include <string>

namespace rc {

inline constexpr const char* kWindowTitlePrefix = "raycaster";

// "raycaster — <device> — 3.21 ms — sphere 1: ksm 1.00 ksp 150", `sphere` counted from 1;
// a moving frame's preview at 1/`preview_divisor` of the size says so after the time:
// "12.40 ms (preview 1/2)".
std::string windowTitle(const std::string& device_name, double frame_ms, std::size_t sphere,
                        MaterialValues material, int preview_divisor = 1);

// Shown until the first frame is there (the program may still be building).
std::string startingWindowTitle(const std::string& device_name);

// ksp with as many decimals as matter at its size: 150, 20.5, 1.25.
std::string formatKsp(double ksp);

} // namespace rc
