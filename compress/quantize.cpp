#include "compress/quantize.h"

#include <algorithm>
#include <cmath>

namespace btfx::compress {
using format::quantizeValue;
using format::vectorScale;

QuantizedExpansion quantize(const Expansion& e, uint32_t bits) {
  QuantizedExpansion out;
  out.bits = bits;
  out.dims = e.dims;
  out.alpha.assign(e.alpha.begin(), e.alpha.end());
  out.q.resize(e.order());
  out.scales.resize(e.order());
  for (size_t m = 0; m < e.order(); ++m) {
    const size_t n = e.dims[m];
    out.q[m].resize(e.terms() * n);
    out.scales[m].resize(e.terms());
    for (size_t r = 0; r < e.terms(); ++r) {
      const double* x = e.factors[m].data() + r * n;
      const float s = vectorScale(x, n, bits);
      out.scales[m][r] = s;
      for (size_t i = 0; i < n; ++i) out.q[m][r * n + i] = quantizeValue(x[i], s, bits);
    }
  }
  return out;
}

Expansion dequantize(const QuantizedExpansion& q) {
  Expansion e(q.dims);
  e.alpha.assign(q.alpha.begin(), q.alpha.end());
  for (size_t m = 0; m < q.dims.size(); ++m) {
    const size_t n = q.dims[m];
    e.factors[m].resize(q.terms() * n);
    for (size_t r = 0; r < q.terms(); ++r) {
      const double s = double(q.scales[m][r]) / kQuantMax;
      for (size_t i = 0; i < n; ++i) e.factors[m][r * n + i] = s * double(q.q[m][r * n + i]);
    }
  }
  return e;
}

QuantizedDc quantizeDc(const std::vector<double>& dc) {
  QuantizedDc out;
  out.scale = vectorScale(dc.data(), dc.size());
  out.q.resize(dc.size());
  for (size_t i = 0; i < dc.size(); ++i) out.q[i] = quantizeValue(dc[i], out.scale);
  return out;
}

std::vector<double> dequantizeDc(const QuantizedDc& dc) {
  std::vector<double> out(dc.q.size());
  const double s = double(dc.scale) / kQuantMax;
  for (size_t i = 0; i < out.size(); ++i) out[i] = s * double(dc.q[i]);
  return out;
}

} // namespace btfx::compress
