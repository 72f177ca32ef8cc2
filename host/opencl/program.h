// Building an OpenCL program for one device, through the program cache where it keeps
// that device's programs.
#pragma once

#include "host/opencl/opencl.h"
#include "host/opencl/program_cache.h"

#include <string>

namespace rc {

// What identifies a built program in the cache: the platform, the device, its driver,
// the build options and a hash of the kernel source.
std::string programCacheKey(const cl::Device& device, const std::string& options);

// Whether the program cache keeps `device`'s programs: every device's but PoCL's while
// PoCL keeps its own kernel cache. That one holds the built program and each kernel that
// ran; handing the binary back (CL_PROGRAM_BINARIES) makes PoCL compile every kernel once
// more, for any work-group size, only to serialise it: much of a first start
// (docs/experiments.md).
bool programCacheKeeps(const cl::Device& device);

// Builds the kernels for `device` with `options`, from `cache`'s binary where it holds one that the
// driver builds and makes kernels of, else from source (then stored there, where the
// driver hands its binary back). Where programCacheKeeps is false `cache` is not used. On failure
// throws RuntimeFailure whose message holds the options and every device's build log.
struct BuiltProgram {
    cl::Program program;
    bool from_cache = false; // loaded from `cache`'s binary rather than compiled
    std::string cache_note;  // an entry that was there but not used, and why (or empty)
};
BuiltProgram buildProgram(const cl::Context& context, const cl::Device& device,
                          const std::string& options, const ProgramCache& cache = {});

} // namespace rc
