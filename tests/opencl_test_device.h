// The OpenCL device the kernel tests run on: PoCL's CPU device in CI, whatever is
// there elsewhere. Without one a test is skipped, except under CI=true, where a
// missing device fails the test (CI always has PoCL).
#pragma once

#include "host/opencl/device.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace rc::test {

inline bool runningInCi()
{
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

// The device, or nullopt after recording a skip (or, in CI, a failure).
inline std::optional<DeviceChoice> testDevice()
{
    try {
        return selectDevice(DeviceRequest{});
    } catch (const std::exception& e) {
        if (runningInCi())
            ADD_FAILURE() << "CI=true but no OpenCL device: " << e.what();
        return std::nullopt;
    }
}

} // namespace rc::test

// Use at the top of a test body: binds `device` or leaves the test.
#define RC_REQUIRE_DEVICE(device)                                                                  \
    const auto device##_choice = ::rc::test::testDevice();                                         \
    if (!device##_choice) {                                                                        \
        if (!::rc::test::runningInCi())                                                            \
            GTEST_SKIP() << "no OpenCL device";                                                    \
        return;                                                                                    \
    }                                                                                              \
    const cl::Device& device = device##_choice->device
