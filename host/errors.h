// The two kinds of failure the program reports, each with its exit status.
// main() catches them in one place; everything else only throws.
#pragma once

#include <stdexcept>
#include <string>

namespace rc {

// The user asked for something that is not allowed (a flag, a value, a file's content).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The request was fine but could not be carried out (no device, build failure, I/O).
class RuntimeFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitUsage = 2;

} // namespace rc
