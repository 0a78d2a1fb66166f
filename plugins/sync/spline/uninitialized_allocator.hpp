#pragma once
/// \file
/// An allocator whose containers leave new elements uninitialised when they are
/// value-initialised: `resize(n)` of a large vector that is then filled does not first
/// zero (and fault in) every page in one thread. sync.spline's own (the SDK's public headers
/// hold no allocator types).

#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace kinelab_sync {

/// std::allocator, except that construct(p) with no arguments default-initialises (for
/// double: leaves the value indeterminate) instead of value-initialising (zero).
/// Every other construction is std::allocator's.
template <class T>
class UninitializedAllocator : public std::allocator<T> {
 public:
  /// The same allocator for another element type.
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;  ///< the rebound allocator
  };
  /// std::allocator's constructors.
  using std::allocator<T>::allocator;
  /// Default-initialises `*p` (no zeroing for trivial types).
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  /// Constructs `*p` from `args`.
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace kinelab_sync
