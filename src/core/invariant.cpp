#include "playmaker/core/invariant.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace playmaker {
namespace {

std::atomic<std::uint64_t> g_failures{0};
// The first site, published once: the strings are literals, so the pointers stay valid.
std::atomic<const char*> g_condition{nullptr};
std::atomic<const char*> g_file{nullptr};
std::atomic<int> g_line{0};
std::atomic<bool> g_first_taken{false};

}  // namespace

std::uint64_t invariant_failures() {
  return g_failures.load(std::memory_order_relaxed);
}

InvariantSite first_invariant_failure() {
  // g_condition is stored last (release): once it is seen, file and line are too.
  const char* condition = g_condition.load(std::memory_order_acquire);
  if (condition == nullptr) return {};
  return {condition, g_file.load(std::memory_order_relaxed),
          g_line.load(std::memory_order_relaxed)};
}

namespace detail {

void invariant_abort(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant failed: %s\n", file, line, condition);
  std::fflush(stderr);
  std::abort();
}

void invariant_count(const char* condition, const char* file, int line) {
  g_failures.fetch_add(1, std::memory_order_relaxed);
  if (!g_first_taken.exchange(true, std::memory_order_relaxed)) {
    g_file.store(file, std::memory_order_relaxed);
    g_line.store(line, std::memory_order_relaxed);
    g_condition.store(condition, std::memory_order_release);
  }
}

}  // namespace detail
}  // namespace playmaker
