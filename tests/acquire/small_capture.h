#pragma once
// Test support for the texture stage: a small-rig synthetic capture made once per test run, and a
// silhouette stand-in (the true mesh's own coverage) so that texture tests do not depend on the hull.
#include <filesystem>
#include <string>

#include <unistd.h>

#include "acquire/mesh_io.h"
#include "acquire/silhouette.h"
#include "acquire/visibility.h"
#include "capture/format/capture_set.h"
#include "capture/synth/synth.h"

namespace btfx::acquire::testing {

inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(BTFX_TEST_OUTPUT_DIR) / "acquire" / name;
  std::filesystem::remove_all(p);
  std::filesystem::remove_all(capture::truthFolderFor(p));
  std::filesystem::create_directories(p.parent_path());
  return p;
}

inline capture::SynthOptions smallSynth(const std::filesystem::path& out, int size = 96) {
  capture::SynthOptions o;
  o.object = "postbox";
  o.output = out;
  o.width = o.height = size;
  o.rig = "small";
  o.triangles = 1500;
  o.latticeViews = o.novelViews = 1;
  return o;
}

// The small-rig post box at 96 x 96, made on first use. CTest runs each test case as its own process,
// several at once, so each process makes its own (named by its pid): a shared folder would be deleted
// and rewritten under another process's feet.
inline const std::filesystem::path& smallCapture() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = scratchDir("small-postbox-" + std::to_string(::getpid()));
    capture::runSynth(smallSynth(d));
    return d;
  }();
  return dir;
}

// Where mesh covers each view's pixels: the silhouette a perfect background subtraction would give.
inline Silhouettes meshSilhouettes(const capture::CaptureSet& set, const capture::Mesh& mesh) {
  Silhouettes s;
  s.turntableCount = set.rig.turntableCount;
  s.cameraCount = int(set.rig.cameras.size());
  for (int a = 0; a < s.turntableCount; ++a)
    for (int b = 0; b < s.cameraCount; ++b) {
      const ViewProjection view(set.rig, a, b);
      const DepthRaster depth(mesh, view);
      cv::Mat1b m(set.rig.height, set.rig.width);
      for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) m(y, x) = std::isfinite(depth.at(x, y)) ? 255 : 0;
      s.masks.push_back(m);
    }
  return s;
}

} // namespace btfx::acquire::testing
