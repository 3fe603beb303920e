// Page-sized buffers (one value per atlas texel: 1024² × 48 bytes for SH) are written once,
// soon after they are allocated, so a bake spends a noticeable share of its time in page
// faults (3.5 ms per MB on the 2-core VM of docs/performance.md, about 0.3 s per gazebo
// bake). assignPageBuffer allocates without touching, asks Linux to back the range with
// transparent huge pages (where the kernel runs them in "madvise" or "always" mode; a no-op
// otherwise and on other systems), then fills it: 512 times fewer faults. The values are
// those of vector::assign.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace glim::cook {

inline void adviseHugePages(void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), size_t(end - begin), MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

template <class T>
void assignPageBuffer(std::vector<T>& v, size_t count, const T& value) {
  std::vector<T>().swap(v);
  v.reserve(count);
  if (count * sizeof(T) >= (size_t(4) << 20)) adviseHugePages(v.data(), count * sizeof(T));
  v.assign(count, value);
}

}  // namespace glim::cook
