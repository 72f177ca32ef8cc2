// How the kernel computes.
#pragma once

#include <string>

namespace rc {

enum class Precision {
    Precise, // float, the well-conditioned intersection; passes every accuracy test
    Double,  // fp64 throughout, where the device has it
};

std::string precisionName(Precision p);

} // namespace rc
