#pragma once
// CPU time spent by the calling thread. Unlike the wall clock it does not grow while a
// loaded machine preempts the thread, nor with the work of other threads (a fleet plans
// in several), so caps and timings read from it are the same run to run.
#include <ctime>

namespace inlane {

inline double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace inlane
