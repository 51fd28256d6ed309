#include "compress/svd_baseline.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "compress/symmetric_eigen.h"

namespace btfx::compress {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

SvdTruncation truncatedSvd(const Tensor& b, double targetSquared, size_t maxTerms, size_t extraTerms) {
  assert(b.order() == 2);
  const Eigen::Index rows = Eigen::Index(b.dims[0]), cols = Eigen::Index(b.dims[1]);
  Eigen::Map<const RowMatrix> m(b.data.data(), rows, cols);
  // Through the Gram matrix of the smaller side (136 x 136 for a paper-sized polygon against its 2592
  // textures), as the mode projections do: its eigenvalues are the squared singular values, its
  // eigenvectors one side's singular vectors, and the other side follows as B^T u / s (or B v / s).
  // The squared values are exact to about eps s_1^2, far below any truncation the rule asks for;
  // values at that round-off level count as zero.
  const bool texelSide = rows <= cols;
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(texelSide ? rows : cols, texelSide ? rows : cols);
  if (texelSide) gram.selfadjointView<Eigen::Lower>().rankUpdate(m);
  else gram.selfadjointView<Eigen::Lower>().rankUpdate(m.transpose());
  const SymmetricEigen eig = symmetricEigen(gram);
  const size_t n = size_t(eig.values.size());
  const double roundOff = double(n) * std::numeric_limits<double>::epsilon() * std::max(n > 0 ? eig.values(0) : 0.0, 0.0);
  std::vector<double> s(n);
  for (size_t k = 0; k < n; ++k) {
    const double lambda = eig.values(Eigen::Index(k));
    s[k] = lambda > roundOff ? std::sqrt(lambda) : 0.0;
  }
  // tail[k] = energy left after keeping k triplets, summed from the small end so nothing cancels.
  std::vector<double> tail(n + 1, 0.0);
  for (size_t k = n; k-- > 0;) tail[k] = tail[k + 1] + s[k] * s[k];
  size_t keep = 0;
  while (keep < n && keep < maxTerms && tail[keep] > targetSquared) ++keep;
  keep = std::min({keep + extraTerms, n, maxTerms});
  while (keep > 0 && s[keep - 1] == 0.0) --keep; // zero singular values carry nothing

  SvdTruncation out{Expansion({b.dims[0], b.dims[1]}), tail[keep]};
  std::vector<std::vector<double>> vectors(2);
  for (size_t k = 0; k < keep; ++k) {
    const Eigen::VectorXd side = eig.vectors.col(Eigen::Index(k));
    Eigen::VectorXd u, v;
    if (texelSide) u = side, v = (m.transpose() * side) / s[k];
    else v = side, u = (m * side) / s[k];
    Eigen::Index big;
    u.cwiseAbs().maxCoeff(&big);
    if (u(big) < 0) {
      u = -u;
      v = -v;
    }
    vectors[0].assign(u.data(), u.data() + u.size());
    vectors[1].assign(v.data(), v.data() + v.size());
    out.expansion.append(s[k], vectors);
  }
  return out;
}

} // namespace btfx::compress
