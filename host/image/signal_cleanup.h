// Removing a half-written temporary file when the program is killed by a signal
// (Ctrl-C, SIGTERM, SIGHUP, SIGQUIT): the destructors that normally remove it never run.
#pragma once

#include <filesystem>

namespace rc {

// Installs the handlers (once; signals the parent set to "ignore" stay ignored). The
// handler unlinks the registered path with async-signal-safe calls only, then restores
// the default action and re-raises, so the program still dies of the signal.
void installSignalCleanup();

// The one temporary file to remove if a signal arrives; replaces any earlier one.
// Paths longer than the handler's fixed buffer (PATH_MAX) are not covered.
void registerTemporaryFile(const std::filesystem::path& path);

// Nothing to remove any more (the file was renamed into place or removed).
void unregisterTemporaryFile();

} // namespace rc
