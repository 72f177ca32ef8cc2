// How the kernel computes: what the user asks for (--precision) and what the kernel is
// built with.
#pragma once

#include <string>

namespace rc {

// --precision
enum class Precision {
    Precise, // float with the well-conditioned forms; fp64 where the scene is beyond float
    Fast,    // textbook roots, fewer Newton steps
    Double,  // fp64 throughout, where the device has it
};

// What a program is built with.
enum class KernelArithmetic {
    Float,
    FastFloat,
    Double,
};

std::string arithmeticName(KernelArithmetic a);

} // namespace rc
