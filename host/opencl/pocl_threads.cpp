#include "host/opencl/pocl_threads.h"

#include <cstdlib>

namespace rc {

void pinPoclThreadsUnlessChosen()
{
    constexpr int kKeepTheUsersValue = 0; // setenv's `overwrite`
    setenv("POCL_AFFINITY", "1", kKeepTheUsersValue);
}

} // namespace rc
