#include "capture/render/camera_encode.h"
#include "image/srgb.h"

#include <array>
#include <cmath>

namespace btfx::capture {
namespace {

// Linear-to-sRGB table over [0, 1], interpolated: at 4096 entries the error is below 0.01 code values.
constexpr int kLutSize = 4096;
// Noise from 12-bit quantiles of the standard normal: finer than one code value at any sigma the
// platform uses, and one hash gives all three channels.
constexpr int kNormalTableSize = 4096;

struct Tables {
  std::array<float, kLutSize + 1> srgb255;
  std::array<float, kNormalTableSize> normal;
  Tables() {
    for (int i = 0; i <= kLutSize; ++i) srgb255[size_t(i)] = 255.0f * image::linearToSrgb(float(i) / kLutSize);
    // Inverse normal CDF at the bin centres, by bisection on erfc (done once).
    for (int i = 0; i < kNormalTableSize; ++i) {
      const double p = (i + 0.5) / kNormalTableSize;
      double lo = -10, hi = 10;
      for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      normal[size_t(i)] = float(0.5 * (lo + hi));
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

} // namespace

uint64_t mixHash(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double normalFromHash(uint64_t h) {
  // Box-Muller on two 26-bit uniforms in (0, 1).
  const double u1 = (double(h >> 38) + 0.5) / double(1ull << 26), u2 = (double((h >> 12) & ((1ull << 26) - 1)) + 0.5) / double(1ull << 26);
  return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

cv::Mat encodeSrgb8(const float* linear, int width, int height, float sigma, uint64_t seed, uint64_t key) {
  const Tables& t = tables();
  cv::Mat out(height, width, CV_8UC3);
  const uint64_t imageKey = mixHash(mixHash(seed) ^ key);
  for (int y = 0; y < height; ++y) {
    uint8_t* row = out.ptr<uint8_t>(y);
    for (int x = 0; x < width; ++x) {
      const size_t i = size_t(y) * size_t(width) + size_t(x);
      const uint64_t h = sigma > 0 ? mixHash(imageKey + i) : 0;
      for (int c = 0; c < 3; ++c) {
        float v = linear[3 * i + size_t(c)];
        v = v < 0 ? 0 : (v > 1 ? 1 : v);
        const float f = v * kLutSize;
        const int k = std::min(int(f), kLutSize - 1);
        float code = t.srgb255[size_t(k)] + (t.srgb255[size_t(k) + 1] - t.srgb255[size_t(k)]) * (f - float(k));
        if (sigma > 0) code += sigma * t.normal[(h >> (12 * c)) & (kNormalTableSize - 1)];
        const int q = code <= 0 ? 0 : int(code + 0.5f);
        row[3 * x + (2 - c)] = uint8_t(q < 0 ? 0 : (q > 255 ? 255 : q)); // BGR
      }
    }
  }
  return out;
}

} // namespace btfx::capture
