#include "format/quantized.h"

#include <algorithm>
#include <cmath>

namespace btfx::format {

size_t tuckerBytes(const QuantizedTucker& t) {
  size_t n = 2 * t.core.size() + 4 * t.coreScales.size();
  for (size_t m = 0; m < t.q.size(); ++m) n += 2 * t.q[m].size() + 4 * t.scales[m].size();
  return n;
}

float vectorScale(const double* x, size_t n) {
  double big = 0;
  for (size_t i = 0; i < n; ++i) big = std::max(big, std::abs(x[i]));
  return float(big);
}

int16_t quantizeValue(double x, float scale) {
  if (scale == 0.0f) return 0;
  const double v = std::round(x / double(scale) * kQuantMax);
  return int16_t(std::clamp(v, -kQuantMax, kQuantMax));
}

} // namespace btfx::format
