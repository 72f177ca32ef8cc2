// A device copy of a host array that the kernels only read.
#pragma once

#include "host/opencl/opencl.h"

#include <vector>

namespace rc {

template <class T>
cl::Buffer readOnlyBuffer(const cl::Context& context, const std::vector<T>& items)
{
    // OpenCL has no empty buffers: an empty array (no lights of a kind, no list entries)
    // still gets one slot. A full one is copied once, by OpenCL, not first into a temporary
    // (tile lists run to hundreds of MiB).
    const T empty_slot{};
    const T* data = items.empty() ? &empty_slot : items.data();
    const std::size_t count = items.empty() ? 1 : items.size();
    return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(T) * count,
                      const_cast<T*>(data));
}

} // namespace rc
