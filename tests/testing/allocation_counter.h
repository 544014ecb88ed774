// Counts heap calls, for the tests that prove a step allocation-free (fixed-size Eigen in the
// hot path, docs/testing.md "No allocation").
//
// Including this header REPLACES malloc/calloc/realloc/free/aligned_alloc/posix_memalign and
// every global operator new/delete of the test executable with counting versions (glibc's
// __libc_* entry points do the work), so include it from exactly one source file: the test's
// own *_test.cc. Then:
//
//   long n = testing::CountAllocations([&] { for (...) controller.Step(in, dt, &out); });
//   EXPECT_EQ(n, 0);
//
// In the sanitizer build (HANDY_SANITIZED defined) ASan owns the allocator: the replacement is
// compiled out, kAllocationCounterAvailable is false and the tests skip with
// HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER().
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace handy::testing::allocation_counter_detail {
inline std::atomic<bool> counting{false};
inline std::atomic<long> calls{0};
inline void Count() noexcept {
  if (counting.load(std::memory_order_relaxed)) calls.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace handy::testing::allocation_counter_detail

#if !defined(HANDY_SANITIZED)

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
void* __libc_memalign(size_t, size_t);

// The C allocator (noexcept as glibc declares it).
void* malloc(size_t n) noexcept {
  handy::testing::allocation_counter_detail::Count();
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) noexcept {
  handy::testing::allocation_counter_detail::Count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) noexcept {
  handy::testing::allocation_counter_detail::Count();
  return __libc_realloc(p, n);
}
void free(void* p) noexcept {
  if (p) handy::testing::allocation_counter_detail::Count();
  __libc_free(p);
}
void* aligned_alloc(size_t alignment, size_t n) noexcept {
  handy::testing::allocation_counter_detail::Count();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) noexcept {
  handy::testing::allocation_counter_detail::Count();
  void* p = __libc_memalign(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}

// The global operator new/delete (every form forwards to the counted C allocator; GCC cannot
// see that new and free match underneath).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (void* p = malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return malloc(n ? n : 1); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return malloc(n ? n : 1); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = aligned_alloc(static_cast<size_t>(a), n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free(p); }
#pragma GCC diagnostic pop

#endif  // !HANDY_SANITIZED

namespace handy::testing {

#if defined(HANDY_SANITIZED)
inline constexpr bool kAllocationCounterAvailable = false;
#else
inline constexpr bool kAllocationCounterAvailable = true;
#endif

/// Counts the heap calls (allocations and frees) made while it lives. Not nestable.
class AllocationWindow {
 public:
  AllocationWindow() {
    allocation_counter_detail::calls = 0;
    allocation_counter_detail::counting = true;
  }
  ~AllocationWindow() { allocation_counter_detail::counting = false; }
  AllocationWindow(const AllocationWindow&) = delete;
  AllocationWindow& operator=(const AllocationWindow&) = delete;
  long count() const { return allocation_counter_detail::calls.load(); }
};

/// The number of heap calls `f()` makes.
template <class F>
long CountAllocations(F&& f) {
  AllocationWindow w;
  f();
  return w.count();
}

}  // namespace handy::testing

/// Skips the test (with the reason) where the allocator cannot be counted (sanitizer build).
#define HANDY_SKIP_WITHOUT_ALLOCATION_COUNTER()                                               \
  do {                                                                                        \
    if (!::handy::testing::kAllocationCounterAvailable) {                                     \
      GTEST_SKIP() << "the sanitizer build owns the allocator: heap calls cannot be counted " \
                      "here; the regular build (scripts/test.sh) runs this test";             \
    }                                                                                         \
  } while (0)
