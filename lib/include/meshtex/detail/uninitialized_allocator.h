// meshtex core, implementation detail of Image (core.h) and of
// raster::TexelCoverage: not part of the API, and free to change with them.
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace meshtex::detail {

// An allocator that leaves elements default-initialised (for float: not
// written), so an image about to be filled by parallel loops is not first
// zeroed by one thread; its pages are touched where they are written.
// Trivially copyable types are not even default-initialised, which for a
// struct with member initialisers (raster::TexelSample) would write them:
// allocation alone creates such objects (C++20 implicit object creation),
// and the owner writes every element before reading it.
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
        if constexpr (!std::is_trivially_copyable_v<U>) ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

}  // namespace meshtex::detail
