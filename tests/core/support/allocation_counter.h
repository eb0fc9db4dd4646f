#pragma once
// Counts every heap allocation of the test executable that includes this header (once: it
// replaces the global operator new), to check that per-frame code allocates nothing.

#include <atomic>
#include <cstdlib>
#include <new>

namespace egoreach::test {
inline std::atomic<long> g_allocations{0};

inline long allocation_count() {
  return g_allocations.load(std::memory_order_relaxed);
}
}  // namespace egoreach::test

void* operator new(std::size_t size) {
  egoreach::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size))
    return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
