#pragma once
// Runs fn(i) for i in [0, count) on `threads` std::threads (0 = all cores). Work is handed out one
// index at a time, so results written by index are the same for any thread count. The first exception
// thrown by fn stops the hand-out and is rethrown on the calling thread.
#include <cstddef>
#include <functional>

namespace btfx::compress {

void parallelFor(size_t count, size_t threads, const std::function<void(size_t)>& fn);

// The thread count parallelFor uses for `threads` (0 = hardware concurrency, at least 1).
size_t resolveThreads(size_t threads);

} // namespace btfx::compress
