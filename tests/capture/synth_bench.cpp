// Benchmark (not a test): times `btfx synth` for one object on a rig and reads the result back with the
// validating reader. Usage: btfx_capture_bench [default|small] [size] [object] [out-dir]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "capture/format/capture_set.h"
#include "capture/synth/synth.h"

int main(int argc, char** argv) {
  using namespace btfx::capture;
  SynthOptions o;
  o.rig = argc > 1 ? argv[1] : "default";
  o.width = o.height = argc > 2 ? std::atoi(argv[2]) : 512;
  o.object = argc > 3 ? argv[3] : "postbox";
  o.output = argc > 4 ? argv[4] : "/tmp/btfx-capture-bench";
  try {
    const SynthReport r = runSynth(o);
    std::printf("synth %s %s %dx%d: %zu images, object %.2f s, capture %.2f s, truth %.2f s, total %.2f s\n",
                o.object.c_str(), o.rig.c_str(), o.width, o.height, r.images, r.objectSeconds, r.captureSeconds,
                r.truthSeconds, r.totalSeconds);
    const auto t0 = std::chrono::steady_clock::now();
    btfx::Result<CaptureSet> set = readCaptureSet(o.output);
    const double read = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!set) {
      std::fprintf(stderr, "read back failed: %s\n", set.error().describe().c_str());
      return 1;
    }
    std::printf("read back and validated in %.2f s\n", read);
  } catch (const btfx::Failure& f) {
    std::fprintf(stderr, "error: %s\n", f.error().describe().c_str());
    return f.error().exitCode();
  }
  return 0;
}
