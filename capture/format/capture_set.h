#pragma once
// Reading a btfx-capture set (capture/FORMAT.md) with everything checked before any work starts:
// rig.json field by field, the angular lattice, and that every slot's image is either present (with the
// rig's size) or listed missing, never both or neither.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "capture/format/rig.h"
#include "base/error.h"

namespace btfx::capture {

struct CaptureSet {
  std::filesystem::path dir;
  Rig rig;
  Lattice lattice;
  std::vector<std::filesystem::path> images; // by slotIndex; empty path for a missing slot
  std::filesystem::path scan;                // scan.ply, or empty when there is none
  std::vector<std::string> warnings;         // what was ignored ("rig.json: unknown field ..."), for the user

  const std::filesystem::path& image(const Slot& s) const;
};

// Reads and validates the capture set in dir. checkImageHeaders reads each image's header (not its
// pixels) to check its size. Any fault is an input Error naming the file and, in rig.json, the field.
Result<CaptureSet> readCaptureSet(const std::filesystem::path& dir, bool checkImageHeaders = true);

// Decodes one image of the set as linear RGB in OpenCV's B, G, R channel order, CV_32FC3: 8- and 16-bit
// PNGs are decoded from sRGB, EXR is taken as linear. An unreadable file or one of the wrong size or
// channel count is an input Error naming the file. The slot must not be missing (assert).
Result<cv::Mat> loadCaptureImage(const CaptureSet& set, const Slot& slot);
// The same for camera b's background image.
Result<cv::Mat> loadBackgroundImage(const CaptureSet& set, int b);

} // namespace btfx::capture
