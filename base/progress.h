#pragma once
// A progress bar for long work. It draws on stderr only when stderr is a terminal (never in CI logs or
// pipes), at most ten times a second; advance() may be called from any thread.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace btfx {

class Progress {
public:
  Progress(std::string label, uint64_t total);
  ~Progress(); // finishes the line if one was drawn
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(uint64_t steps = 1);
  bool drawing() const { return enabled_; }

private:
  void draw(uint64_t done, bool final);

  std::string label_;
  uint64_t total_;
  std::atomic<uint64_t> done_{0};
  bool enabled_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
};

} // namespace btfx
