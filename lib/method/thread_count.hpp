// OpenMP's thread count for the parallel regions a scope starts, and the
// caller's count back when the scope ends by any way out: a return, an
// exception, a failed ASSERT in a test.
#pragma once

#include <omp.h>

namespace sphconv {

class ScopedThreadCount {
 public:
  explicit ScopedThreadCount(int threads) : before_(omp_get_max_threads()) { omp_set_num_threads(threads); }
  ~ScopedThreadCount() { omp_set_num_threads(before_); }
  ScopedThreadCount(const ScopedThreadCount&) = delete;
  ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;

 private:
  int before_;
};

}  // namespace sphconv
