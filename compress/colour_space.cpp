#include "compress/colour_space.h"

#include <cassert>
#include <cmath>

namespace btfx::compress {

const double kLumChroma[3][3] = {{1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)},
                                 {1 / std::sqrt(2.0), -1 / std::sqrt(2.0), 0},
                                 {1 / std::sqrt(6.0), 1 / std::sqrt(6.0), -2 / std::sqrt(6.0)}};

void rgbToLumChroma(std::span<float> values, size_t n) {
  assert(values.size() >= 3 * n);
  for (size_t k = 0; k < n; ++k) {
    const double rgb[3] = {values[k], values[n + k], values[2 * n + k]};
    for (size_t c = 0; c < 3; ++c)
      values[c * n + k] = float(kLumChroma[c][0] * rgb[0] + kLumChroma[c][1] * rgb[1] + kLumChroma[c][2] * rgb[2]);
  }
}

void lumChromaToRgb(std::span<double> values, size_t n) {
  assert(values.size() >= 3 * n);
  for (size_t k = 0; k < n; ++k) {
    const double ycc[3] = {values[k], values[n + k], values[2 * n + k]};
    for (size_t c = 0; c < 3; ++c)
      values[c * n + k] = kLumChroma[0][c] * ycc[0] + kLumChroma[1][c] * ycc[1] + kLumChroma[2][c] * ycc[2];
  }
}

} // namespace btfx::compress
