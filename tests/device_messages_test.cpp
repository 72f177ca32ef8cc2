// selectDevice's reasons, built from counts and names: no device needed.
// The kind is a word of its own, not pasted in ("no OpenCL any device on any of the 1 platform(s)",
// "platform 0 has 1 any device(s)"), and the platforms are named.
#include "host/opencl/device.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

const std::string kPocl = "Portable Computing Language";

TEST(DeviceMessages, NoDeviceNamesTheTypeAskedForAndEveryPlatform)
{
    EXPECT_EQ(noDeviceMessage(DeviceKind::All, {kPocl}),
              "no OpenCL device on any of the 1 platform(s): Portable Computing Language (see "
              "--list-devices)");
    EXPECT_EQ(noDeviceMessage(DeviceKind::Gpu, {kPocl, "rusticl", "Clover"}),
              "no OpenCL GPU device on any of the 3 platform(s): Portable Computing Language, "
              "rusticl, Clover (see --list-devices)");
    EXPECT_EQ(noDeviceMessage(DeviceKind::Cpu, {"Clover"}),
              "no OpenCL CPU device on any of the 1 platform(s): Clover (see --list-devices)");
    // The default takes the first GPU, else the first CPU device, never an accelerator.
    EXPECT_EQ(noDeviceMessage(DeviceKind::Default, {kPocl}),
              "no OpenCL GPU or CPU device on any of the 1 platform(s): Portable Computing "
              "Language (see --list-devices)");
}

// The default CPU device comes from the platform measured fastest, whatever the loader's
// order: PoCL, then Intel's runtime, then any other, then rusticl and Clover.
TEST(DefaultDevice, CpuPlatformsRankAsMeasured)
{
    EXPECT_LT(cpuPlatformRank(kPocl), cpuPlatformRank("Intel(R) OpenCL"));
    EXPECT_LT(cpuPlatformRank("Intel(R) OpenCL"), cpuPlatformRank("Some Vendor's OpenCL"));
    EXPECT_LT(cpuPlatformRank("Some Vendor's OpenCL"), cpuPlatformRank("rusticl"));
    EXPECT_LT(cpuPlatformRank("rusticl"), cpuPlatformRank("Clover"));
}

TEST(DeviceMessages, NoDeviceOnAPlatformNamesIt)
{
    EXPECT_EQ(noDeviceOnPlatformMessage(DeviceKind::Default, 0, kPocl),
              "platform 0 (Portable Computing Language) has no device (see --list-devices)");
    EXPECT_EQ(noDeviceOnPlatformMessage(DeviceKind::All, 2, "Clover"),
              "platform 2 (Clover) has no device (see --list-devices)");
    EXPECT_EQ(noDeviceOnPlatformMessage(DeviceKind::Gpu, 0, kPocl),
              "platform 0 (Portable Computing Language) has no GPU device (see --list-devices)");
    EXPECT_EQ(noDeviceOnPlatformMessage(DeviceKind::Cpu, 1, "rusticl"),
              "platform 1 (rusticl) has no CPU device (see --list-devices)");
}

TEST(DeviceMessages, DeviceIndexOutOfRangeGivesTheCountAndTheIndices)
{
    EXPECT_EQ(deviceIndexMessage(DeviceKind::Default, 5, 0, kPocl, 1),
              "device index 5 is out of range: platform 0 (Portable Computing Language) has 1 "
              "device(s), indices 0..0 (see --list-devices)");
    EXPECT_EQ(deviceIndexMessage(DeviceKind::All, 3, 1, "NVIDIA CUDA", 2),
              "device index 3 is out of range: platform 1 (NVIDIA CUDA) has 2 device(s), "
              "indices 0..1 (see --list-devices)");
    EXPECT_EQ(deviceIndexMessage(DeviceKind::Gpu, 4, 0, "NVIDIA CUDA", 4),
              "device index 4 is out of range: platform 0 (NVIDIA CUDA) has 4 GPU device(s), "
              "indices 0..3 (see --list-devices)");
}

} // namespace
} // namespace rc
