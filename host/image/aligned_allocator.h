// An allocator for frames that an OpenCL CPU device can render into in place: PoCL
// uses a CL_MEM_USE_HOST_PTR buffer without a copy only when its base address is
// aligned to the device's CL_DEVICE_MEM_BASE_ADDR_ALIGN (128 bytes there).
#pragma once

#include <cstddef>
#include <new>

namespace rc {

inline constexpr std::size_t kFrameAlignment = 4096; // a page: enough for any device seen

template <class T> struct FrameAllocator {
    using value_type = T;

    FrameAllocator() = default;
    template <class U> FrameAllocator(const FrameAllocator<U>&) noexcept {}

    T* allocate(std::size_t n)
    {
        return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kFrameAlignment}));
    }
    void deallocate(T* p, std::size_t) noexcept
    {
        ::operator delete (p, std::align_val_t{kFrameAlignment});
    }

    template <class U> bool operator==(const FrameAllocator<U>&) const noexcept { return true; }
};

} // namespace rc
