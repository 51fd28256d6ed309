#pragma once
// Decoding a capture image for the texture stage, which decodes every image once per polygon batch: the
// same result as capture::loadCaptureImage (linear RGB floats in B, G, R order, CV_32FC3; the same checks and
// errors) but with the sRGB decode by table (256 or 65536 entries) instead of a pow per sample, and
// without OpenCV's own thread pool (the stage already runs one image per thread).
#include <opencv2/core.hpp>

#include "capture/format/capture_set.h"
#include "compress/base/error.h"

namespace btfx::acquire {

Result<cv::Mat> loadImageLinear(const capture::CaptureSet& set, const capture::Slot& slot);

} // namespace btfx::acquire
