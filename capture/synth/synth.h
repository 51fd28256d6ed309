#pragma once
// The virtual capture platform (`btfx synth`): photographs a built-in object on a rig the way the paper's
// platform does and writes a btfx-capture set, plus its ground truth in a sibling folder "<DIR>-truth".
#include <cstdint>
#include <filesystem>
#include <string>

#include "capture/objects/object.h"

namespace btfx::capture {

struct SynthOptions {
  std::string object = "postbox";   // builtinObjectNames()
  std::filesystem::path output;     // the capture folder
  int width = 512, height = 512;
  std::string rig = "default";      // "default" (the paper's) or "small"
  double noiseSigma = 2.0;          // camera read noise, 8-bit code values
  bool scan = false;                // also write scan.ply
  uint64_t seed = 1;
  int triangles = kDefaultTriangles;
  int threads = 0;                  // 0: one per core
  int latticeViews = 6, novelViews = 6; // ground-truth images on and off the lattice
  bool truth = true;
};

struct SynthReport {
  std::filesystem::path capture, truth;
  size_t triangles = 0, images = 0, missing = 0, truthViews = 0;
  double objectSeconds = 0, captureSeconds = 0, truthSeconds = 0, totalSeconds = 0;
};

// The ground-truth folder of a capture folder: "<capture>-truth" beside it.
std::filesystem::path truthFolderFor(const std::filesystem::path& capture);

// Writes the capture set (and ground truth). Bad options are Failure(Input) naming the option; I/O
// failures are Failure(Runtime). Nothing is left at the outputs on failure. Draws a progress bar on a
// terminal. Same options, same bytes.
SynthReport runSynth(const SynthOptions& options);

} // namespace btfx::capture
