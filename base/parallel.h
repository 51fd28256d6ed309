#pragma once
// The one thread pool: runs fn(i) for i in [0, count) on `threads` std::threads (0 = all cores). Work is
// handed out one index at a time and results are written by index, so the output does not depend on the
// thread count or the order the items finish in. The first exception thrown by fn stops the hand-out and
// is rethrown on the calling thread after the other threads stop taking items.
#include <cstddef>
#include <functional>

namespace btfx {

void parallelFor(size_t count, size_t threads, const std::function<void(size_t)>& fn);
// The same with a signed count from an option (threads <= 0: all cores).
inline void parallelFor(size_t count, int threads, const std::function<void(size_t)>& fn) {
  parallelFor(count, threads > 0 ? size_t(threads) : size_t(0), fn);
}

// The thread count parallelFor uses for `threads` (0 = hardware concurrency, at least 1).
size_t resolveThreads(size_t threads);

} // namespace btfx
