#pragma once

#include <sys/mman.h>

#include <cstdint>
#include <vector>

namespace reliefseg::detail {

/// Reserves room for n elements and, for large arrays, asks the kernel to back them with
/// transparent huge pages before they are first touched. Filling fresh memory is dominated by
/// page faults (seen: 18 ms per 24 MB in 4 KiB pages, 6 ms in 2 MiB pages on the project's
/// machine), which is most of the cost of loading a mesh of millions of vertices.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t(1) << 21;
  const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(v.data() + v.capacity()) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

/// `v.assign(n, value)` in memory prepared by reserve_huge.
template <class T>
void assign_huge(std::vector<T>& v, std::size_t n, const T& value) {
  reserve_huge(v, n);
  v.assign(n, value);
}

}  // namespace reliefseg::detail
