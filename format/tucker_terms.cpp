#include "format/tucker_terms.h"

#include <vector>

namespace btfx::format {
namespace {

// Appends one quantised vector (its own scale) to mode m of `out`.
void appendVector(QuantizedExpansion& out, size_t m, const std::vector<double>& x) {
  const float s = vectorScale(x.data(), x.size());
  out.scales[m].push_back(s);
  for (double v : x) out.q[m].push_back(quantizeValue(v, s));
}

} // namespace

ModelChannel svdFormOfTucker(const ModelChannel& channel) {
  const QuantizedTucker& t = channel.tucker;
  ModelChannel out;
  out.method = Method::Svd;
  out.dc = channel.dc;
  if (t.coreSize() == 0) {
    out.terms.dims = {t.dims.empty() ? 0 : t.dims[0], t.dims.size() > 2 ? t.dims[1] * t.dims[2] : 0};
    return out;
  }
  const size_t r0 = t.ranks[0], r1 = t.ranks[1], r2 = t.ranks[2], n0 = t.dims[0], n1 = t.dims[1], n2 = t.dims[2];
  auto basis = [&](size_t m, size_t k, size_t i) { return double(t.scales[m][k]) * t.q[m][k * t.dims[m] + i] / kQuantMax; };
  QuantizedExpansion& e = out.terms;
  e.dims = {n0, n1 * n2};
  e.q.resize(2);
  e.scales.resize(2);
  std::vector<double> u0(n0), c(n1 * n2), g2(r1 * n2);
  for (size_t k0 = 0; k0 < r0; ++k0) {
    const double coreScale = double(t.coreScales[k0]) / kQuantMax;
    for (size_t k1 = 0; k1 < r1; ++k1) // (G[k0] U2^T)[k1][l]
      for (size_t l = 0; l < n2; ++l) {
        double sum = 0;
        for (size_t k2 = 0; k2 < r2; ++k2) sum += double(t.core[(k0 * r1 + k1) * r2 + k2]) * basis(2, k2, l);
        g2[k1 * n2 + l] = coreScale * sum;
      }
    for (size_t v = 0; v < n1; ++v)
      for (size_t l = 0; l < n2; ++l) {
        double sum = 0;
        for (size_t k1 = 0; k1 < r1; ++k1) sum += basis(1, k1, v) * g2[k1 * n2 + l];
        c[v * n2 + l] = sum;
      }
    for (size_t i = 0; i < n0; ++i) u0[i] = basis(0, k0, i);
    e.alpha.push_back(1.0f);
    appendVector(e, 0, u0);
    appendVector(e, 1, c);
  }
  return out;
}

} // namespace btfx::format
