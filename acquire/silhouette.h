#pragma once
// Silhouettes by background subtraction (paper section 3): one mask per view (turntable index a,
// camera b), shared by every lamp of that view, so that a region dark under one lamp (unlit, shadowed)
// is still found where another lamp lights it. Contract between the hull (carving) and texture stages.
#include <vector>

#include <opencv2/core.hpp>

#include "capture/format/capture_set.h"
#include "compress/base/error.h"

namespace btfx::acquire {

struct Silhouettes {
  int turntableCount = 0, cameraCount = 0;
  std::vector<cv::Mat1b> masks; // masks[a * cameraCount + b]: 255 object, 0 background; image size
  const cv::Mat1b& at(int a, int b) const { return masks[size_t(a * cameraCount + b)]; }
};

} // namespace btfx::acquire
