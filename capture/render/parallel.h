#pragma once
// Runs work items on a few threads. Items are independent and results are written by item index, so
// the output does not depend on the thread count or the order the items finish in.
#include <cstddef>
#include <functional>

namespace btfx::capture {

// Calls work(i) for i in [0, count) on `threads` threads (0: one per core). The first exception thrown
// by any item is rethrown here after the other threads stop taking items.
void parallelFor(size_t count, int threads, const std::function<void(size_t)>& work);

} // namespace btfx::capture
