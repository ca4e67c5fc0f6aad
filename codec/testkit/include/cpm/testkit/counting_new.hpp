// The global operator new / delete replaced by counting ones, for the benchmarks that report
// heap allocations per call or per frame (docs/benchmarks.md). The codec and the tools allocate
// only through operator new (std::vector, std::string; std::optional payloads live inline), so
// this counts every heap allocation they make. Include it in exactly one translation unit of a
// program: it defines the replacements.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace cpm::testkit::counting {
inline std::atomic<std::uint64_t> allocations{0};
inline std::atomic<std::uint64_t> bytes{0};

inline void* alloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  bytes.fetch_add(size, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
inline void* alloc_aligned(std::size_t size, std::align_val_t al) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  bytes.fetch_add(size, std::memory_order_relaxed);
  auto a = static_cast<std::size_t>(al);
  std::size_t rounded = (size + a - 1) / a * a;
  return std::aligned_alloc(a, rounded == 0 ? a : rounded);
}
// Out of line: if GCC inlines free() into operator delete, it sees
// "new paired with free" and warns (-Wmismatched-new-delete).
[[gnu::noinline]] inline void release(void* p) noexcept { std::free(p); }
}  // namespace cpm::testkit::counting

void* operator new(std::size_t size) {
  if (void* p = cpm::testkit::counting::alloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = cpm::testkit::counting::alloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return cpm::testkit::counting::alloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return cpm::testkit::counting::alloc(size); }
void* operator new(std::size_t size, std::align_val_t al) {
  if (void* p = cpm::testkit::counting::alloc_aligned(size, al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t al) {
  if (void* p = cpm::testkit::counting::alloc_aligned(size, al)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return cpm::testkit::counting::alloc_aligned(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return cpm::testkit::counting::alloc_aligned(size, al);
}
void operator delete(void* p) noexcept { cpm::testkit::counting::release(p); }
void operator delete[](void* p) noexcept { cpm::testkit::counting::release(p); }
void operator delete(void* p, std::size_t) noexcept { cpm::testkit::counting::release(p); }
void operator delete[](void* p, std::size_t) noexcept { cpm::testkit::counting::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { cpm::testkit::counting::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { cpm::testkit::counting::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { cpm::testkit::counting::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { cpm::testkit::counting::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { cpm::testkit::counting::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { cpm::testkit::counting::release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { cpm::testkit::counting::release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  cpm::testkit::counting::release(p);
}
