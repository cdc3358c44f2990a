#pragma once
// Counts the global operator new calls of this thread while a CountAllocations lives, in the
// spirit of Drake's common/test_utilities/limit_malloc.h: the test binary that links
// counting_new.cpp replaces every global operator new and delete with ones that count and then
// use malloc and free. Only operator new is seen: a direct malloc (Eigen's dynamic matrices,
// C libraries) is not counted.
//
// With PLAYMAKER_ALLOC_BACKTRACE=1 in the environment, every counted allocation also prints a
// backtrace to stderr (for finding where a loop allocates; run under `c++filt`).

namespace playmaker::testing {

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;

  // operator new calls on this thread since construction.
  [[nodiscard]] long count() const;

 private:
  long start_;
};

}  // namespace playmaker::testing
