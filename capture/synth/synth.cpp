#include "capture/synth/synth.h"

#include <atomic>
#include <chrono>
#include <csignal>

#include "capture/format/capture_writer.h"
#include "capture/format/staging_folder.h"
#include "capture/render/camera_encode.h"
#include "base/parallel.h"
#include "capture/render/scene.h"
#include "capture/render/view_render.h"
#include "capture/synth/scan.h"
#include "capture/synth/truth.h"
#include "base/error.h"
#include "base/progress.h"

namespace btfx::capture {
namespace fs = std::filesystem;
namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::atomic<bool> gInterrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free); // set from a signal handler

extern "C" void onInterrupt(int) { gInterrupted = true; }

// While alive, Ctrl-C (SIGINT) and SIGTERM make the workers stop and unwind, so that the staging folders'
// destructors remove them: an interrupted synth leaves nothing behind.
class InterruptGuard {
public:
  InterruptGuard() {
    gInterrupted = false;
    previousInt_ = std::signal(SIGINT, onInterrupt);
    previousTerm_ = std::signal(SIGTERM, onInterrupt);
  }
  ~InterruptGuard() {
    std::signal(SIGINT, previousInt_);
    std::signal(SIGTERM, previousTerm_);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static void check() {
    if (gInterrupted) throw Failure(runtimeError("interrupted; nothing was written"));
  }

private:
  void (*previousInt_)(int);
  void (*previousTerm_)(int);
};

// Noise keys: images by slot number, backgrounds in their own range.
constexpr uint64_t kBackgroundKey = 1ull << 40;

void checkOptions(const SynthOptions& o) {
  if (o.output.empty()) throw Failure(inputError({}, "-o", "an output folder is required"));
  if (o.width < 8 || o.height < 8 || o.width > 8192 || o.height > 8192)
    throw Failure(inputError({}, "--size", "expected 8 to 8192 pixels each way"));
  if (o.rig != "default" && o.rig != "small") throw Failure(inputError({}, "--rig", "expected default or small"));
  if (!(o.noiseSigma >= 0 && o.noiseSigma <= 64)) throw Failure(inputError({}, "--noise", "expected 0 to 64 code values"));
  if (o.threads < 0 || o.threads > 256) throw Failure(inputError({}, "--threads", "expected 0 to 256"));
}

} // namespace

fs::path truthFolderFor(const fs::path& capture) {
  fs::path c = capture;
  if (c.filename().empty()) c = c.parent_path();
  return c.parent_path() / (c.filename().string() + "-truth");
}

SynthReport runSynth(const SynthOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  checkOptions(o);
  SynthReport report;
  const Rig rig = o.rig == "small" ? smallRig(o.width, o.height) : defaultRig(o.width, o.height);

  Object object = makeBuiltinObject(o.object, o.triangles);
  report.triangles = object.mesh.triangles.size();
  Eigen::Matrix4d scanToObject;
  std::vector<std::byte> scanPly;
  if (o.scan) scanPly = plyBytes(simulateScan(object.mesh, o.seed, scanToObject));
  const Scene scene(std::move(object));
  report.objectSeconds = secondsSince(start);

  const auto captureStart = std::chrono::steady_clock::now();
  const InterruptGuard interrupts;
  CaptureWriter writer(o.output, rig);
  std::unique_ptr<StagingFolder> truth;
  if (o.truth) truth = std::make_unique<StagingFolder>(truthFolderFor(o.output), "truth.json");
  report.capture = writer.stagingPath().parent_path() / fs::path(o.output).filename();

  const size_t images = rig.slotCount() - rig.missing.size();
  const size_t truthViews = o.truth ? size_t(o.latticeViews + o.novelViews) : 0;
  Progress progress("synth " + o.object, images + truthViews);
  auto viewCamera = [&](int a, int b) {
    const RigCamera& c = rig.cameras[size_t(b)];
    return ViewCamera{c.K, c.worldToCamera, rig.width, rig.height, a * rig.turntableStepDeg};
  };

  for (int b = 0; b < int(rig.cameras.size()); ++b) {
    std::vector<float> linear(size_t(rig.width) * size_t(rig.height) * 3);
    renderBackground(viewCamera(0, b), linear.data());
    writer.writeBackground(b, encodeSrgb8(linear.data(), rig.width, rig.height, float(o.noiseSigma), o.seed,
                                          kBackgroundKey + uint64_t(b)));
  }

  // One job per (turntable, camera): trace once, then shade and write every lamp condition.
  const int cameras = int(rig.cameras.size());
  parallelFor(size_t(rig.turntableCount * cameras), o.threads, [&](size_t job) {
    const int a = int(job) / cameras, b = int(job) % cameras;
    const ViewSamples view = traceView(scene, viewCamera(a, b));
    std::vector<float> linear(size_t(rig.width) * size_t(rig.height) * 3);
    for (int g = 0; g < rig.lampCircleCount; ++g)
      for (int d = 0; d < int(rig.lamps.size()); ++d) {
        const Slot s{a, b, g, d};
        if (rig.isMissing(s)) continue;
        InterruptGuard::check();
        const Eigen::Vector3d l = lightDirectionObject(rig, s);
        shadeView(scene, view, Vec3{float(l.x()), float(l.y()), float(l.z())}, linear.data());
        writer.writeImage(s, encodeSrgb8(linear.data(), rig.width, rig.height, float(o.noiseSigma), o.seed,
                                         uint64_t(slotIndex(rig, s))));
        progress.advance();
      }
  });
  if (o.scan) writer.writeFile("scan.ply", scanPly);
  report.captureSeconds = secondsSince(captureStart);

  const auto truthStart = std::chrono::steady_clock::now();
  if (truth)
    report.truthViews = writeTruth(truth->path(), fs::path(o.output).filename().string(), scene, rig, o,
                                   o.scan ? &scanToObject : nullptr, progress);
  report.truthSeconds = secondsSince(truthStart);

  InterruptGuard::check();
  // Commit the truth first: a capture set never appears without the truth it was promised with.
  if (truth) {
    truth->commit();
    report.truth = truth->target();
  }
  writer.commit();
  report.capture = o.output;
  report.images = images;
  report.missing = rig.missing.size();
  report.totalSeconds = secondsSince(start);
  return report;
}

} // namespace btfx::capture
