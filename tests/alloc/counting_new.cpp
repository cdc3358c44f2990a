#include "counting_new.h"

#include <execinfo.h>
#include <unistd.h>

#include <cstdlib>
#include <new>

namespace playmaker::testing {
namespace {

// Per thread, so that gtest's or a logger thread's allocations never count against the loop
// under test. thread_local of a trivial type in the executable needs no allocation itself.
thread_local long t_allocations = 0;
thread_local int t_live_counters = 0;
thread_local bool t_in_backtrace = false;

bool backtrace_wanted() {
  static const bool wanted = [] {
    const char* v = std::getenv("PLAYMAKER_ALLOC_BACKTRACE");
    if (v == nullptr || v[0] != '1') return false;
    // backtrace() loads libgcc on its first call, which allocates: do that now.
    void* frames[4];
    (void)backtrace(frames, 4);
    return true;
  }();
  return wanted;
}

void counted() {
  ++t_allocations;
  if (t_live_counters == 0 || t_in_backtrace || !backtrace_wanted()) return;
  t_in_backtrace = true;
  void* frames[32];
  const int n = backtrace(frames, 32);
  static const char kHeader[] = "--- counted allocation\n";
  (void)!write(2, kHeader, sizeof kHeader - 1);
  backtrace_symbols_fd(frames, n, 2);  // writes straight to the fd, no malloc
  t_in_backtrace = false;
}

void* allocate(std::size_t size) {
  counted();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* allocate_aligned(std::size_t size, std::align_val_t align) {
  counted();
  const std::size_t a = static_cast<std::size_t>(align);
  // aligned_alloc wants a size that is a multiple of the alignment.
  const std::size_t rounded = (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded == 0 ? a : rounded)) return p;
  throw std::bad_alloc();
}

}  // namespace

CountAllocations::CountAllocations() : start_(t_allocations) {
  (void)backtrace_wanted();
  ++t_live_counters;
}

CountAllocations::~CountAllocations() {
  --t_live_counters;
}

long CountAllocations::count() const {
  return t_allocations - start_;
}

}  // namespace playmaker::testing

// The replaceable global allocation functions ([new.delete]); every form, so that none falls
// back to the library's (which would allocate uncounted, or free what it did not allocate).
using playmaker::testing::allocate;
using playmaker::testing::allocate_aligned;

void* operator new(std::size_t size) {
  return allocate(size);
}
void* operator new[](std::size_t size) {
  return allocate(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t align) {
  return allocate_aligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return allocate_aligned(size, align);
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return allocate_aligned(size, align);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  try {
    return allocate_aligned(size, align);
  } catch (...) {
    return nullptr;
  }
}

void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
