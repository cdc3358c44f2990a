#pragma once
// Our own invariants, checked where a module is entered and where an index is used unchecked
// (STYLE.md habit 7: "our own invariants are asserts with a safe fallback"). In the spirit of
// Drake's DRAKE_DEMAND, but an expression that says whether the condition held:
//
//   if (!PLAYMAKER_INVARIANT(id >= 0 && id < kMaxRobots)) return halted_command(id);
//   const Cell& c = cells_[i];   // after PLAYMAKER_INVARIANT(i < cells_.size())
//
// With assertions on (the test and sanitizer presets: no NDEBUG), a broken invariant prints
// "file:line: invariant failed: <condition>" to stderr and aborts, so a test that reaches it
// fails at the line that broke. In release (NDEBUG, the build that drives robots) it is counted
// and the macro yields false: the caller takes its safe fallback and the frame goes on. Nothing is
// written from the frame then: the competition loop reports the count and the first place
// (`invariant_failures()`, `first_invariant_failure()`) through its own logger, off the frame.

#include <cstdint>

namespace playmaker {

// Where an invariant failed: the condition's text and its file and line (static strings).
struct InvariantSite {
  const char* condition = nullptr;
  const char* file = nullptr;
  int line = 0;
};

// Release-mode failures since the start of the process (all threads).
[[nodiscard]] std::uint64_t invariant_failures();
// The first release-mode failure; a default site (condition == nullptr) when there was none.
[[nodiscard]] InvariantSite first_invariant_failure();

namespace detail {
// Prints the site and aborts.
[[noreturn]] void invariant_abort(const char* condition, const char* file, int line);
// Counts the failure and keeps the first site.
void invariant_count(const char* condition, const char* file, int line);
}  // namespace detail

}  // namespace playmaker

#ifdef NDEBUG
// `, false` in sight of the compiler: the fallback is known taken, and the optimiser does not
// warn about the code after it as if a broken invariant could reach it.
#define PLAYMAKER_INVARIANT(condition) \
  (static_cast<bool>(condition) ||     \
   (::playmaker::detail::invariant_count(#condition, __FILE__, __LINE__), false))
#else
#define PLAYMAKER_INVARIANT(condition) \
  (static_cast<bool>(condition) ||     \
   (::playmaker::detail::invariant_abort(#condition, __FILE__, __LINE__), false))
#endif
