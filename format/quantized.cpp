#include "format/quantized.h"

#include <algorithm>
#include <cmath>

namespace btfx::format {

size_t tuckerBytes(const QuantizedTucker& t) {
  size_t n = 2 * t.core.size() + 4 * t.coreScales.size();
  for (size_t m = 0; m < t.q.size(); ++m) n += 2 * t.q[m].size() + 4 * t.scales[m].size();
  return n;
}

namespace {
double codeStep(uint32_t bits) { return double(1u << (16 - bits)); }
double largestCode(uint32_t bits) { return double((1u << (bits - 1)) - 1); }
} // namespace

float vectorScale(const double* x, size_t n, uint32_t bits) {
  double big = 0;
  for (size_t i = 0; i < n; ++i) big = std::max(big, std::abs(x[i]));
  if (bits >= 16) return float(big);
  return float(big * kQuantMax / (largestCode(bits) * codeStep(bits)));
}

int16_t quantizeValue(double x, float scale, uint32_t bits) {
  if (scale == 0.0f) return 0;
  if (bits >= 16) {
    const double v = std::round(x / double(scale) * kQuantMax);
    return int16_t(std::clamp(v, -kQuantMax, kQuantMax));
  }
  const double c = std::round(x / double(scale) * kQuantMax / codeStep(bits));
  return int16_t(std::clamp(c, -largestCode(bits), largestCode(bits)) * codeStep(bits));
}

size_t expansionBytes(const QuantizedExpansion& e) {
  size_t codes = 0;
  for (size_t n : e.dims) codes += n * e.terms();
  return (codes * e.bits + 7) / 8 + 4 * e.terms() * (e.dims.size() + 1);
}

void expandDc(QuantizedDc& dc) {
  const QuantizedExpansion& f = dc.factors;
  if (f.terms() == 0 || f.dims.size() != 2) return;
  const size_t views = f.dims[0], lights = f.dims[1];
  std::vector<double> dense(views * lights, 0.0);
  for (size_t k = 0; k < f.terms(); ++k) {
    const double s0 = double(f.scales[0][k]) / kQuantMax, s1 = double(f.scales[1][k]) / kQuantMax;
    for (size_t v = 0; v < views; ++v) {
      const double a = double(f.alpha[k]) * s0 * double(f.q[0][k * views + v]);
      for (size_t l = 0; l < lights; ++l) dense[v * lights + l] += a * s1 * double(f.q[1][k * lights + l]);
    }
  }
  dc.scale = vectorScale(dense.data(), dense.size());
  dc.q.resize(dense.size());
  for (size_t i = 0; i < dense.size(); ++i) dc.q[i] = quantizeValue(dense[i], dc.scale);
}

size_t dcBytes(const QuantizedDc& dc) {
  if (dc.factored()) {
    size_t elements = 0;
    for (size_t n : dc.factors.dims) elements += n;
    return (2 * dc.factors.terms() * elements + 3) / 4 * 4 + 12 * dc.factors.terms();
  }
  return dc.q.empty() ? 0 : 2 * dc.q.size() + 4;
}

} // namespace btfx::format
