#include "acquire/stage_meter.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/resource.h>

namespace btfx::acquire {
namespace {

bool resetPeak() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5";
  f.flush();
  return bool(f);
}

// A "Vm...:" line of /proc/self/status (KiB), in MiB; 0 where it is absent.
double statusMiB(const std::string& field) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(field, 0) == 0) {
      std::istringstream in(line.substr(field.size()));
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
  return 0;
}

} // namespace

double StageMeter::processResidentMiB() { return statusMiB("VmRSS:"); }

double StageMeter::processPeakMiB() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0; // Linux reports KiB
}

double StageMeter::processCpuSeconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

void StageMeter::begin(std::string name) {
  stages_.push_back({std::move(name), 0, 0, true});
  reset_ = resetPeak();
  start_ = std::chrono::steady_clock::now();
  cpuStart_ = processCpuSeconds();
}

void StageMeter::end() {
  StageMeasure& s = stages_.back();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  s.cpuSeconds = processCpuSeconds() - cpuStart_;
  const double hwm = statusMiB("VmHWM:");
  s.peakExact = reset_ && hwm > 0;
  s.peakMiB = s.peakExact ? hwm : processPeakMiB();
}

} // namespace btfx::acquire
