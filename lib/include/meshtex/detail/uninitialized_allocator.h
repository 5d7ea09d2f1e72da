// meshtex core, implementation detail of Image (core.h): not part of the
// API, and free to change with Image.
#pragma once

#include <memory>
#include <new>
#include <utility>

namespace meshtex::detail {

// An allocator that leaves elements default-initialised (for float: not
// written), so an image about to be filled by parallel loops is not first
// zeroed by one thread; its pages are touched where they are written.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

}  // namespace meshtex::detail
