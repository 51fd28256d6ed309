#pragma once
// The one image decoder of btfx: a PNG (8- or 16-bit sRGB; gray, RGB or RGBA) or an EXR (linear) file to
// linear float pixels in OpenCV's channel order, B, G, R and, when asked for, A. The sRGB decode is by
// table (one entry per code, from image/srgb.h), so decoding costs no pow per sample and needs no thread
// pool of OpenCV's (callers decode one image per thread); alpha stays linear coverage. Safe on hostile
// files: sizes bounded, codec errors caught, Input errors naming the file.
#include <filesystem>

#include <opencv2/core.hpp>

#include "base/error.h"

namespace btfx::image {

// Bound on image sides read from files: 16k x 16k is far beyond any capture or render btfx makes, and
// keeps a hostile header from asking for an unbounded allocation.
constexpr int kMaxImageSide = 16384;

enum class Channels { Bgr, Bgra };

// CV_32FC3 (Bgr: a gray image is spread to three channels, an alpha channel dropped) or CV_32FC4 (Bgra:
// alpha 1 where the file has none).
Result<cv::Mat> readLinear(const std::filesystem::path& path, Channels channels);
// Bgr, refusing an image that is not width x height ("image is WxH, expected ...").
Result<cv::Mat> readLinear(const std::filesystem::path& path, int width, int height);

} // namespace btfx::image
