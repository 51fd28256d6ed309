#include "image/image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace btfx::image {

DiffReport compareImages(const ImageData& actual, const ImageData& reference, const DiffTolerance& tolerance) {
  DiffReport r;
  r.sameSize = actual.width == reference.width && actual.height == reference.height;
  if (!r.sameSize) return r;
  r.difference = ImageData(actual.width, actual.height);
  const size_t pixels = size_t(actual.width) * size_t(actual.height);
  double squared = 0; // long sum: double
  for (size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    r.difference.rgba[i * 4 + 3] = 1.0f;
    if (tolerance.coveredOnly && actual.rgba[i * 4 + 3] < 254.5f / 255.0f) continue;
    ++r.comparedPixels;
    for (int c = 0; c < (tolerance.coveredOnly ? 3 : 4); ++c) {
      const float a = actual.rgba[i * 4 + size_t(c)], b = reference.rgba[i * 4 + size_t(c)];
      const int ca = c < 3 ? linearToSrgb8(a) : unorm8(a);
      const int cb = c < 3 ? linearToSrgb8(b) : unorm8(b);
      const int d = std::abs(ca - cb);
      worst = std::max(worst, d);
      if (c < 3) {
        squared += double(d) * d;
        r.difference.rgba[i * 4 + size_t(c)] = srgbToLinear(std::min(1.0f, float(d) * 8.0f / 255.0f));
      }
    }
    r.maxDifference = std::max(r.maxDifference, worst);
    if (worst > tolerance.perChannel) ++r.failingPixels;
  }
  const size_t n = r.comparedPixels;
  const double mse = n ? squared / double(n * 3) : 0.0;
  r.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  r.failingFraction = n ? double(r.failingPixels) / double(n) : 0.0;
  // Nothing compared is no evidence of a match.
  r.passed = n > 0 && r.failingFraction <= tolerance.maxFailingFraction && r.psnr >= tolerance.minPsnr;
  return r;
}

} // namespace btfx::image
