#pragma once
// Replaces the global operator new and delete with ones that count allocations, for tests that show a
// hot path allocates nothing. Include it in exactly one source file of a test program (it defines the
// replacement functions, which a program may have only once).

#include <atomic>
#include <cstdlib>
#include <new>

namespace drape::test {
/// operator new calls so far in this program.
inline std::atomic<long> allocationCount{0};
}  // namespace drape::test

void* operator new(std::size_t size) {
  ++drape::test::allocationCount;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  ++drape::test::allocationCount;
  const auto align = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(align, (size + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
