#pragma once
// An allocator for the large tables that searches read at random (the exact solver's
// merge-distance tables and fourth-cell lists, the configuration store's hash table). With
// 4 KiB pages nearly every such access also misses the TLB; blocks of 2 MiB or more are
// aligned to 2 MiB and marked with madvise(MADV_HUGEPAGE), which Linux honours when
// transparent huge pages are set to "madvise" or "always" (Debian's default is
// "madvise"). Elsewhere the hint is a no-op and the memory behaves as any other. Not for arrays that grow by appending (the store's
// arena, the per-node vectors): their nodes are read mostly while recent, and a fresh
// huge page is zeroed by the kernel at a cost that the fewer TLB misses did not repay.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tilt {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t huge = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(std::size_t count) {
    const std::size_t bytes = count * sizeof(T);
    const std::size_t align = bytes >= huge ? huge : alignof(T) > alignof(std::max_align_t) ? alignof(T) : alignof(std::max_align_t);
    const std::size_t rounded = (bytes + align - 1) / align * align;
    void* p = std::aligned_alloc(align, rounded ? rounded : align);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= huge) ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint: failure leaves ordinary pages
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

/// A vector whose large buffers sit on huge pages where the system allows it.
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace tilt
