// Echoing what the user wrote in a message without letting it take over the terminal:
// quoted and escaped, cut when long, numbers at full precision.
#pragma once

#include <cstddef>
#include <string>

namespace rc {

// Text echoed in a message is cut after this many bytes, with a note of its length.
inline constexpr std::size_t kMaxEchoedBytes = 40;

// `text` in double quotes with ", \ and control characters (C0, DEL and C1) escaped,
// cut after kMaxEchoedBytes with "... (N bytes)" appended.
std::string quotedEscaped(const std::string& text);

// `text` (already printable, e.g. a JSON dump) cut after kMaxEchoedBytes with
// "... (N bytes)" appended.
std::string shortened(const std::string& text);

// The shortest decimal that reads back as `value`: 1e-320, 0.1, 150.
std::string fullPrecision(double value);

} // namespace rc
