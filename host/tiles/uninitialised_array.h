// Room for n objects that is not written until used: its pages are not even touched, so a
// structure sized for the worst case (a node per slot of the whole cone tree) costs only
// what is filled in. `new T[n]` would zero every member that has a default initializer.
// For trivially copyable, trivially destructible aggregates, whose objects C++20 creates
// implicitly when storage from operator new is assigned to.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>

namespace rc {

struct StorageDelete {
    void operator()(void* p) const { ::operator delete[](p); }
};

template <class T> using UninitialisedArray = std::unique_ptr<T[], StorageDelete>;

template <class T> UninitialisedArray<T> uninitialisedArray(std::size_t n)
{
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
    return UninitialisedArray<T>(static_cast<T*>(::operator new[](n * sizeof(T))));
}

} // namespace rc
