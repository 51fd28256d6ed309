#include "base/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace btfx {

size_t resolveThreads(size_t threads) {
  if (threads == 0) threads = std::thread::hardware_concurrency();
  return std::max<size_t>(threads, 1);
}

void parallelFor(size_t count, size_t threads, const std::function<void(size_t)>& fn) {
  threads = std::min(resolveThreads(threads), std::max<size_t>(count, 1));
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  auto worker = [&] {
    for (size_t i; !stop && (i = next++) < count;) {
      try {
        fn(i);
      } catch (...) {
        std::lock_guard lock(errorMutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

} // namespace btfx
