#include "host/opencl/kernel_path.h"

#include "host/errors.h"
#include "host/message_text.h"

#include <sstream>
#include <string_view>

namespace rc {

bool avx512AllowedBy(const EnvironmentLookup& environment)
{
    const char* value = environment(kAvx512Switch);
    if (!value)
        return true;
    const std::string_view v = value;
    if (v == "1" || v == "on")
        return true;
    if (v == "0" || v == "off")
        return false;
    throw UsageError(std::string(kAvx512Switch) + " is " + quotedEscaped(value) +
                     "; allowed: 0 or off (the portable kernel code), 1 or on (AVX-512's "
                     "instructions where the kernel compiler targets them; the default)");
}

KernelPath kernelPathOf(const cl::Program& program)
{
    std::istringstream names(program.getInfo<CL_PROGRAM_KERNEL_NAMES>());
    std::string name;
    while (std::getline(names, name, ';'))
        if (name == kAvx512PathKernelName)
            return KernelPath::Avx512;
    return KernelPath::Portable;
}

std::string kernelPathName(KernelPath path)
{
    return path == KernelPath::Avx512 ? "AVX-512 (kernels/avx512.cl)" : "portable";
}

} // namespace rc
