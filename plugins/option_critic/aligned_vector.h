// Buffers aligned to a cache line. Vectorised kernels peel unaligned heads before their main
// loop, so the summation order of a reduction depends on the buffer's address; fixing the
// alignment keeps results bit-identical between a run and its resumed copy.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace optionher::oc {

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};

  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}

  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlignment); }

  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const CacheLineAllocator<U>&) const { return false; }
};

template <class T>
using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace optionher::oc
