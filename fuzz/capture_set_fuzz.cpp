// The capture-set reader (capture/format/capture_set.h) on a folder made from the input: the input up to
// its first NUL byte is rig.json; what follows, if anything, replaces background/cam0.png. The other
// files are a fixed tiny set, written once per process: 4x4 PNGs for the rig the seeds describe
// (turntable and lamp circle 2 x 180 deg, 2 cameras, 1 lamp: images a0[01]_b0[01]_g0[01]_d00.png and
// background/cam0.png, cam1.png). When the set reads, the background and first present image are decoded.
#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include "capture/format/capture_set.h"
#include "fuzz/fuzz_target.h"

namespace {

constexpr int kSide = 4, kTurns = 2, kCameras = 2, kLamps = 1;

// The fixed files, and the bytes of a valid background for cam0.
const std::filesystem::path& captureDir(std::vector<uint8_t>& background) {
  static std::vector<uint8_t> png;
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = btfx::fuzz::scratchDir() / "set";
    std::filesystem::create_directories(d / "images");
    std::filesystem::create_directories(d / "background");
    const cv::Mat grey(kSide, kSide, CV_8UC3, cv::Scalar(40, 80, 120));
    cv::imencode(".png", grey, png);
    for (int b = 0; b < kCameras; ++b) cv::imwrite((d / ("background/cam" + std::to_string(b) + ".png")).string(), grey);
    for (int a = 0; a < kTurns; ++a)
      for (int b = 0; b < kCameras; ++b)
        for (int g = 0; g < kTurns; ++g)
          for (int l = 0; l < kLamps; ++l)
            cv::imwrite((d / btfx::capture::slotFileName({a, b, g, l})).string(), grey);
    return d;
  }();
  background = png;
  return dir;
}

} // namespace

BTFX_FUZZ_TARGET(capture_set)(const uint8_t* data, size_t size) {
  try {
    std::vector<uint8_t> background;
    const std::filesystem::path& dir = captureDir(background);
    const uint8_t* end = data + size;
    const uint8_t* nul = std::find(data, end, uint8_t(0));
    btfx::fuzz::writeScratch("set/rig.json", std::span(data, nul));
    if (nul != end) background.assign(nul + 1, end);
    btfx::fuzz::writeScratch("set/background/cam0.png", background);

    const btfx::Result<btfx::capture::CaptureSet> set = btfx::capture::readCaptureSet(dir);
    if (!set) return 0;
    (void)btfx::capture::loadBackgroundImage(set.value(), 0);
    for (const btfx::capture::Slot& s : set.value().rig.allSlots())
      if (!set.value().rig.isMissing(s)) {
        (void)btfx::capture::loadCaptureImage(set.value(), s);
        break;
      }
  } catch (const btfx::Failure&) {
  }
  return 0;
}
