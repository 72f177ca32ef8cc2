// Which code path the kernel compiler took: AVX-512's own instructions (kernels/avx512.cl)
// or the portable code every other device runs. PoCL takes the first for float kernels at
// 16 lanes where it compiles for a CPU with AVX-512; the rest differ only in the last bit
// of a few pixels (docs/performance.md), and RAYCASTER_AVX512=0 asks for the portable code
// on such a CPU too, so that both paths can be tested and timed on one machine.
#pragma once

#include "host/opencl/opencl.h"
#include "host/opencl/pocl_cache.h"

#include <string>

namespace rc {

enum class KernelPath {
    Portable,
    Avx512,
};

// The environment variable that turns the AVX-512 path off ("0" or "off"); "1", "on"
// or unset leave it to the compiler's target.
inline constexpr const char* kAvx512Switch = "RAYCASTER_AVX512";

// Whether `environment` leaves the AVX-512 path on. Throws UsageError for another value.
bool avx512AllowedBy(const EnvironmentLookup& environment);

// The name of the empty kernel a program holds only where it took the AVX-512 path
// (kernels/avx512.cl): the compiler's choice, read back without running anything.
inline constexpr const char* kAvx512PathKernelName = "rc_avx512_path";

// The path `program` (built) took.
KernelPath kernelPathOf(const cl::Program& program);

// "AVX-512 (kernels/avx512.cl)" or "portable".
std::string kernelPathName(KernelPath path);

} // namespace rc
