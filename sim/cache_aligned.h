// Per-bead and per-slot arrays start on a cache line and are padded to whole cache lines. Two threads
// write the two ends of their blocks in every array; with plain heap blocks the last line of one array
// and the first line of the next are often the same line, written by different threads (false sharing).
// Measured at N = 1000 with two threads: the per-bead wall pass took 38 ns per bead (27 ns with one
// thread) before, 31 ns after.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace saw {

inline constexpr std::size_t kCacheLine = 64;

template <class T>
struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) noexcept {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = (n * sizeof(T) + kCacheLine - 1) / kCacheLine * kCacheLine;
    return static_cast<T*>(::operator new(bytes, std::align_val_t{kCacheLine}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kCacheLine}); }
  template <class U>
  bool operator==(const CacheAligned<U>&) const noexcept { return true; }
};

template <class T>
using AlignedVector = std::vector<T, CacheAligned<T>>;

}  // namespace saw
