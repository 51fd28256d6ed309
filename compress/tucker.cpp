#include "compress/tucker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "compress/quantize.h"
#include "compress/subspace.h"

namespace btfx::compress {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Rounds at most; each halves the truncation budget when quantisation left the rule unmet.
constexpr size_t kMaxRounds = 8;
// Share of the target the truncation may take; quantisation gets the rest.
constexpr double kTruncationShare = 0.9;

int16_t quantizeValue(double x, double scale) {
  if (scale == 0.0) return 0;
  return int16_t(std::clamp(std::round(x / scale * kQuantMax), -kQuantMax, kQuantMax));
}

// Stores vectors v[k][i] (rows) with one scale each.
void quantizeRows(const RowMatrix& v, std::vector<int16_t>& q, std::vector<float>& scales) {
  q.resize(size_t(v.size()));
  scales.resize(size_t(v.rows()));
  for (Eigen::Index k = 0; k < v.rows(); ++k) {
    const float s = float(v.row(k).cwiseAbs().maxCoeff());
    scales[size_t(k)] = s;
    for (Eigen::Index i = 0; i < v.cols(); ++i) q[size_t(k * v.cols() + i)] = quantizeValue(v(k, i), double(s));
  }
}

RowMatrix dequantizeRows(const std::vector<int16_t>& q, const std::vector<float>& scales, size_t cols) {
  RowMatrix v(Eigen::Index(scales.size()), Eigen::Index(cols));
  for (size_t k = 0; k < scales.size(); ++k)
    for (size_t i = 0; i < cols; ++i) v(Eigen::Index(k), Eigen::Index(i)) = double(scales[k]) * q[k * cols + i] / kQuantMax;
  return v;
}

} // namespace

Tensor decodeTucker(const QuantizedTucker& t) {
  Tensor out(t.dims);
  if (t.coreSize() == 0) return out;
  const size_t r0 = t.ranks[0], r1 = t.ranks[1], r2 = t.ranks[2];
  const size_t n0 = t.dims[0], n1 = t.dims[1], n2 = t.dims[2];
  const RowMatrix u0 = dequantizeRows(t.q[0], t.scales[0], n0), u1 = dequantizeRows(t.q[1], t.scales[1], n1),
                  u2 = dequantizeRows(t.q[2], t.scales[2], n2); // rows are basis vectors
  // G (r0 r1 x r2) -> (r0 r1 x n2) -> per k0 (r1 x n2) -> (n1 x n2) -> (r0 x n1 n2) -> (n0 x n1 n2).
  RowMatrix g(Eigen::Index(r0 * r1), Eigen::Index(r2));
  for (size_t k0 = 0; k0 < r0; ++k0)
    for (size_t k = 0; k < r1 * r2; ++k)
      g(Eigen::Index(k0 * r1 + k / r2), Eigen::Index(k % r2)) = double(t.coreScales[k0]) * t.core[k0 * r1 * r2 + k] / kQuantMax;
  const RowMatrix g2 = g * u2; // (r0 r1) x n2
  RowMatrix coefficients(Eigen::Index(r0), Eigen::Index(n1 * n2));
  for (size_t k0 = 0; k0 < r0; ++k0) {
    const RowMatrix slice = u1.transpose() * g2.middleRows(Eigen::Index(k0 * r1), Eigen::Index(r1)); // n1 x n2
    coefficients.row(Eigen::Index(k0)) = Eigen::Map<const Eigen::RowVectorXd>(slice.data(), slice.size());
  }
  Eigen::Map<RowMatrix>(out.data.data(), Eigen::Index(n0), Eigen::Index(n1 * n2)).noalias() = u0.transpose() * coefficients;
  return out;
}

QuantizedTucker compressTucker(const Tensor& a, double targetSquared, TuckerStats& stats) {
  double budget = kTruncationShare * targetSquared;
  QuantizedTucker t;
  for (size_t round = 0; round < kMaxRounds; ++round) {
    ++stats.rounds;
    // keepFraction above 1: every mode of at least 8 gets a basis (smaller ones keep the identity).
    const SubspaceProjection p = projectLeadingSubspaces(a, budget, 2.0);
    t = QuantizedTucker{};
    t.dims = a.dims;
    t.ranks = p.core.dims;
    t.q.resize(3);
    t.scales.resize(3);
    for (size_t m = 0; m < 3; ++m) {
      RowMatrix rows;
      if (p.bases[m].empty()) {
        rows = RowMatrix::Identity(Eigen::Index(a.dims[m]), Eigen::Index(a.dims[m]));
      } else {
        rows = Eigen::Map<const RowMatrix>(p.bases[m].data(), Eigen::Index(a.dims[m]), Eigen::Index(t.ranks[m])).transpose();
      }
      quantizeRows(rows, t.q[m], t.scales[m]);
    }
    const size_t slice = t.ranks[1] * t.ranks[2];
    t.core.resize(p.core.size());
    t.coreScales.resize(t.ranks[0]);
    for (size_t k0 = 0; k0 < t.ranks[0]; ++k0) {
      const auto s = Eigen::Map<const Eigen::VectorXd>(p.core.data.data() + k0 * slice, Eigen::Index(slice));
      t.coreScales[k0] = float(s.cwiseAbs().maxCoeff());
      for (size_t k = 0; k < slice; ++k) t.core[k0 * slice + k] = quantizeValue(s(Eigen::Index(k)), double(t.coreScales[k0]));
    }
    Tensor r = decodeTucker(t);
    for (size_t i = 0; i < r.size(); ++i) r.data[i] = a.data[i] - r.data[i];
    stats.residualSquared = squaredNorm(r.data);
    stats.truncationSquared = p.truncationSquared;
    if (stats.residualSquared <= targetSquared) break;
    budget *= 0.5;
  }
  return t;
}

} // namespace btfx::compress
