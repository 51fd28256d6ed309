#pragma once
// Time and peak memory of one pipeline stage, for `btfx acquire`'s report. Peak memory per stage is the
// resident high-water mark (VmHWM) measured after resetting it at the stage's start (Linux clear_refs
// "5"); where the reset is refused, the process's peak so far (getrusage) is reported instead.
#include <chrono>
#include <string>
#include <vector>

namespace btfx::acquire {

struct StageMeasure {
  std::string name;
  double seconds = 0;
  double cpuSeconds = 0;  // user + system time of every thread (on a shared machine, what the work costs)
  double peakMiB = 0;     // resident peak during the stage (or the process's so far, see stagePeakExact)
  bool peakExact = true;  // false: the reset was refused and peakMiB is the process peak so far
};

class StageMeter {
public:
  void begin(std::string name);
  void end();
  const std::vector<StageMeasure>& stages() const { return stages_; }
  // The process's peak resident memory since the last reset (getrusage follows the reset), MiB.
  static double processPeakMiB();
  // The process's resident memory now (VmRSS), MiB.
  static double processResidentMiB();
  static double processCpuSeconds();

private:
  std::vector<StageMeasure> stages_;
  std::chrono::steady_clock::time_point start_;
  double cpuStart_ = 0;
  bool reset_ = false;
};

} // namespace btfx::acquire
