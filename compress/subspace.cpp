#include "compress/subspace.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include <Eigen/Core>

#include "compress/symmetric_eigen.h"

namespace btfx::compress {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Matrix = Eigen::MatrixXd;

// The first mode's unfolding (one n x after row-major matrix) without its all-zero columns: a raw
// database's missing textures are zero after DC separation (61% of the default-rig post box's), and
// neither the Gram nor the projection needs them. `columns` lists the kept ones; empty when all are kept.
struct CompactUnfolding {
  std::vector<uint32_t> columns;
  RowMatrixF matrix; // n x columns.size()
};

// Only worth a copy when a quarter or more of the columns are zero.
constexpr double kCompactShare = 0.75;

void compactZeroColumns(const std::vector<float>& single, size_t n, size_t after, CompactUnfolding& c) {
  c.columns.clear();
  std::vector<uint8_t> nonzero(after, 0);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < after; ++j) nonzero[j] |= single[i * after + j] != 0.0f;
  for (size_t j = 0; j < after; ++j)
    if (nonzero[j]) c.columns.push_back(uint32_t(j));
  if (double(c.columns.size()) > kCompactShare * double(after)) {
    c.columns.clear();
    return;
  }
  c.matrix.resize(Eigen::Index(n), Eigen::Index(c.columns.size()));
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < c.columns.size(); ++k) c.matrix(Eigen::Index(i), Eigen::Index(k)) = single[i * after + c.columns[k]];
}

// Gram matrix of the mode-m unfolding: G = sum over other indices of fibre * fibre^T, formed in float
// (twice the SIMD width of double) from the float copy `single` of the data (made here, for
// projectMode too). It only picks the bases: their eigenvectors are orthonormalised in double, and the
// truncation is measured as ||A||^2 - ||core||^2, summed in double (projectLeadingSubspaces).
// The copy is of the data times `scale`, a power of two that keeps squares within float's range (HDR
// samples of 1e-30 or 1e30); a power of two changes no rounding, so 8-bit data gives the same bits.
// For the first mode, `compact` receives the unfolding without its zero columns where that pays, and
// projectMode then reads it.
Eigen::MatrixXf modeGram(const Tensor& t, size_t m, double scale, std::vector<float>& single, CompactUnfolding& compact) {
  const size_t n = t.dims[m];
  size_t before = 1, after = 1;
  for (size_t k = 0; k < m; ++k) before *= t.dims[k];
  for (size_t k = m + 1; k < t.order(); ++k) after *= t.dims[k];
  single.resize(t.data.size());
  for (size_t i = 0; i < single.size(); ++i) single[i] = float(t.data[i] * scale);
  Eigen::MatrixXf g = Eigen::MatrixXf::Zero(Eigen::Index(n), Eigen::Index(n));
  compact.columns.clear();
  if (before == 1 && after > 1) compactZeroColumns(single, n, after, compact);
  if (!compact.columns.empty()) {
    g.selfadjointView<Eigen::Lower>().rankUpdate(compact.matrix);
  } else if (after == 1) { // the last mode: the unfolding is one (before x n) row-major matrix X, G = X^T X
    Eigen::Map<const RowMatrixF> x(single.data(), Eigen::Index(before), Eigen::Index(n));
    g.selfadjointView<Eigen::Lower>().rankUpdate(x.transpose());
  } else {
    for (size_t p = 0; p < before; ++p) {
      Eigen::Map<const RowMatrixF> slice(single.data() + p * n * after, Eigen::Index(n), Eigen::Index(after));
      g.selfadjointView<Eigen::Lower>().rankUpdate(slice);
    }
  }
  return g; // lower triangle
}

// t x_m B^T: replaces mode m (size n) with r = B.cols() by contracting with the basis, in float from
// t's float copy `single` (modeGram's), into double. The core's entries then carry float round-off,
// about 1e-7 of the data's scale: the truncation, measured from the core, is off by about 1e-7 of
// ||A||^2, far below any rule's target; the rule is checked on the exact residual (channel_compressor).
Tensor projectMode(const Tensor& t, const std::vector<float>& single, const CompactUnfolding& compact, double scale,
                   size_t m, const Matrix& basis) {
  const size_t n = t.dims[m], r = size_t(basis.cols());
  size_t before = 1, after = 1;
  for (size_t k = 0; k < m; ++k) before *= t.dims[k];
  for (size_t k = m + 1; k < t.order(); ++k) after *= t.dims[k];
  std::vector<size_t> dims = t.dims;
  dims[m] = r;
  Tensor out(dims);
  const Eigen::MatrixXf b = basis.cast<float>();
  thread_local RowMatrixF product;
  if (!compact.columns.empty()) { // the zero columns project to zero (out starts at zero)
    product.noalias() = b.transpose() * compact.matrix;
    for (size_t i = 0; i < r; ++i)
      for (size_t k = 0; k < compact.columns.size(); ++k)
        out.data[i * after + compact.columns[k]] = double(product(Eigen::Index(i), Eigen::Index(k))) / scale;
    return out;
  }
  if (after == 1) { // the last mode: one (before x n) by (n x r) product instead of `before` tiny ones
    Eigen::Map<const RowMatrixF> x(single.data(), Eigen::Index(before), Eigen::Index(n));
    product.noalias() = x * b;
    Eigen::Map<RowMatrix>(out.data.data(), Eigen::Index(before), Eigen::Index(r)) = product.cast<double>() / scale;
    return out;
  }
  for (size_t p = 0; p < before; ++p) {
    Eigen::Map<const RowMatrixF> slice(single.data() + p * n * after, Eigen::Index(n), Eigen::Index(after));
    product.noalias() = b.transpose() * slice;
    Eigen::Map<RowMatrix>(out.data.data() + p * r * after, Eigen::Index(r), Eigen::Index(after)) = product.cast<double>() / scale;
  }
  return out;
}

} // namespace

SubspaceProjection projectLeadingSubspaces(const Tensor& a, double budgetSquared, double keepFraction) {
  SubspaceProjection p;
  p.fullDims = a.dims;
  p.bases.resize(a.order());
  const Tensor* current = &a; // the data until a mode is projected (no copy of the full tensor)
  std::vector<size_t> order(a.order());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return a.dims[x] > a.dims[y]; });
  const double perMode = budgetSquared / double(a.order());
  const double aSquared = squaredNorm(a.data);
  std::vector<float> single;
  CompactUnfolding compact;
  // A power of two near 1 / (the data's RMS): the float copies' squares then stay near 1 whatever the
  // data's scale. Projection keeps ||core|| <= ||A||, so one scale serves every mode.
  const double scale = unitRmsScale(aSquared, a.size()), scaleSquared = scale * scale;
  for (size_t m : order) {
    const size_t n = a.dims[m];
    if (n < 8) continue; // too small for a projection to pay
    // Smallest rank whose discarded tail stays within the budget; no vectors where the mode stays whole.
    double tail = 0;
    const auto chooseRank = [&](const Eigen::VectorXd& values) -> Eigen::Index {
      size_t discard = 0;
      tail = 0;
      const auto value = [&](size_t k) { return std::max(values(Eigen::Index(k)), 0.0) / scaleSquared; };
      while (discard < n && tail + value(n - 1 - discard) <= perMode) tail += value(n - 1 - discard++);
      const size_t rank = std::max<size_t>(n - discard, 1);
      return double(rank) > keepFraction * double(n) ? 0 : Eigen::Index(rank);
    };
    const SymmetricEigen eig = symmetricEigenSingle(modeGram(*current, m, scale, single, compact), chooseRank);
    const size_t rank = size_t(eig.vectors.cols());
    if (rank == 0) continue;
    p.truncationSquared += tail;
    p.core = projectMode(*current, single, compact, scale, m, eig.vectors);
    current = &p.core;
    p.bases[m].resize(n * rank);
    Eigen::Map<RowMatrix>(p.bases[m].data(), Eigen::Index(n), Eigen::Index(rank)) = eig.vectors;
  }
  if (current == &a) p.core = a;
  // The float eigenvalues estimate the discarded energy to about 1e-7 of the data's; the measured
  // figure, since the bases are orthonormal, is ||A||^2 - ||P(A)||^2 (to the float projection's round-off).
  else p.truncationSquared = std::max(aSquared - squaredNorm(p.core.data), 0.0);
  return p;
}

Expansion liftExpansion(const SubspaceProjection& p, const Expansion& core) {
  Expansion e(p.fullDims);
  e.alpha = core.alpha;
  for (size_t m = 0; m < p.fullDims.size(); ++m) {
    if (p.bases[m].empty()) {
      e.factors[m] = core.factors[m];
      continue;
    }
    const size_t n = p.fullDims[m], r = core.dims[m];
    Eigen::Map<const RowMatrix> basis(p.bases[m].data(), Eigen::Index(n), Eigen::Index(r));
    Eigen::Map<const RowMatrix> x(core.factors[m].data(), Eigen::Index(core.terms()), Eigen::Index(r));
    e.factors[m].resize(core.terms() * n);
    Eigen::Map<RowMatrix>(e.factors[m].data(), Eigen::Index(core.terms()), Eigen::Index(n)).noalias() =
        x * basis.transpose();
  }
  return e;
}

} // namespace btfx::compress
