#include "base/progress.h"

#include <cstdio>
#include <unistd.h>

namespace btfx {

Progress::Progress(std::string label, uint64_t total)
    : label_(std::move(label)), total_(total ? total : 1), enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), lastDraw_(start_) {}

Progress::~Progress() {
  if (enabled_) draw(done_.load(), true);
}

void Progress::advance(uint64_t steps) {
  const uint64_t done = done_.fetch_add(steps) + steps;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  draw(done, false);
}

void Progress::draw(uint64_t done, bool final) {
  constexpr int kWidth = 30;
  const double fraction = done >= total_ ? 1.0 : double(done) / double(total_);
  const int filled = int(fraction * kWidth);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = 0;
  std::fprintf(stderr, "\r%s [%s] %3d%% %llu/%llu %.1fs%s", label_.c_str(), bar, int(fraction * 100),
               (unsigned long long)done, (unsigned long long)total_, seconds, final ? "\n" : "");
  std::fflush(stderr);
}

} // namespace btfx
