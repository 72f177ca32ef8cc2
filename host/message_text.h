// Echoing what the user wrote in a message without letting it take over the terminal:
// quoted and escaped, cut when long, numbers at full precision.
#pragma once

#include <cstddef>
#include <string>

namespace rc {

// Text echoed in a message is cut after this many bytes, with a note of its length.
inline constexpr std::size_t kMaxEchoedBytes = 40;

// A path echoed in a message is cut only past PATH_MAX: its end is what says which file.
inline constexpr std::size_t kMaxEchoedPathBytes = 4096;

// `text` in double quotes with ", \ and control characters (C0, DEL and C1) escaped,
// cut after `limit` bytes with "... (N bytes)" appended.
std::string quotedEscaped(const std::string& text, std::size_t limit = kMaxEchoedBytes);

// quotedEscaped for a path: "/a/b\nc".
std::string quotedPath(const std::string& path);

// A library's message that holds what the user wrote somewhere in it (CLI11's) is cut after
// this many bytes.
inline constexpr std::size_t kMaxLibraryMessageBytes = 240;

// `text` with control characters escaped as quotedEscaped escapes them, unquoted, cut after
// kMaxLibraryMessageBytes: for such a message, whose user text cannot be told apart.
std::string withControlsEscaped(const std::string& text);

// A path as messages and standard output show it: as it is where quotedPath would change
// nothing but add the quotes and it neither starts nor ends with a space, else quotedPath.
// Unambiguous: a name shown as it is never starts with a double quote, and no name reaches
// the terminal with a control character in it.
std::string shownPath(const std::string& path);

// `text` (already printable, e.g. a JSON dump) cut after kMaxEchoedBytes with
// "... (N bytes)" appended.
std::string shortened(const std::string& text);

// The shortest decimal that reads back as `value`: 1e-320, 0.1, 150.
std::string fullPrecision(double value);

} // namespace rc
