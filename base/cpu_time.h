#pragma once
// CPU time of the calling thread: on a shared machine wall time per tensor counts other jobs too, so
// the benchmark's per-core speeds and the per-phase profile of compression use this clock.
#include <time.h>

namespace btfx {

inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

} // namespace btfx
