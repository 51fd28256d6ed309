#pragma once
// Image comparison for CI render diffs and `btfx diff`: both images are compared as 8-bit sRGB codes
// (what a PNG reference holds). A pixel fails when any RGBA channel differs by more than the per-channel
// tolerance; the comparison passes when the fraction of failing pixels is at most the bound.
#include <cstddef>

#include "image/image_data.h"

namespace btfx::image {

struct DiffTolerance {
  int perChannel = 2;               // in 8-bit codes; lavapipe is deterministic, 2 absorbs rounding of other drivers
  double maxFailingFraction = 0.001; // of all pixels (of the covered pixels with coveredOnly)
  double minPsnr = 0;                // dB; 0: no bound
  // Compare only pixels the actual image fully covers (alpha 1, e.g. a render over a transparent
  // background), colour only: a render of an object against a photograph with a backdrop.
  bool coveredOnly = false;
};

struct DiffReport {
  bool sameSize = false;
  double psnr = 0;            // over RGB codes, dB; infinity when identical
  int maxDifference = 0;      // largest channel difference, 8-bit codes
  size_t comparedPixels = 0; // all pixels, or the covered ones with coveredOnly
  size_t failingPixels = 0;
  double failingFraction = 1;
  bool passed = false;
  ImageData difference;       // |actual - reference| per channel, scaled x8 for visibility; alpha 1
};

DiffReport compareImages(const ImageData& actual, const ImageData& reference, const DiffTolerance& tolerance);

} // namespace btfx::image
