#include "compress/svd_baseline.h"

#include <algorithm>
#include <cassert>

#include <Eigen/Core>
#include <Eigen/SVD>

namespace btfx::compress {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

SvdTruncation truncatedSvd(const Tensor& b, double targetSquared, size_t maxTerms, size_t extraTerms) {
  assert(b.order() == 2);
  const Eigen::Index rows = Eigen::Index(b.dims[0]), cols = Eigen::Index(b.dims[1]);
  Eigen::Map<const RowMatrix> m(b.data.data(), rows, cols);
  Eigen::BDCSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const size_t n = size_t(s.size());
  // tail[k] = energy left after keeping k triplets, summed from the small end so nothing cancels.
  std::vector<double> tail(n + 1, 0.0);
  for (size_t k = n; k-- > 0;) tail[k] = tail[k + 1] + s(Eigen::Index(k)) * s(Eigen::Index(k));
  size_t keep = 0;
  while (keep < n && keep < maxTerms && tail[keep] > targetSquared) ++keep;
  keep = std::min({keep + extraTerms, n, maxTerms});
  while (keep > 0 && s(Eigen::Index(keep - 1)) == 0.0) --keep; // zero singular values carry nothing

  SvdTruncation out{Expansion({b.dims[0], b.dims[1]}), tail[keep]};
  std::vector<std::vector<double>> vectors(2);
  for (size_t k = 0; k < keep; ++k) {
    Eigen::VectorXd u = svd.matrixU().col(Eigen::Index(k));
    Eigen::VectorXd v = svd.matrixV().col(Eigen::Index(k));
    Eigen::Index big;
    u.cwiseAbs().maxCoeff(&big);
    if (u(big) < 0) {
      u = -u;
      v = -v;
    }
    vectors[0].assign(u.data(), u.data() + u.size());
    vectors[1].assign(v.data(), v.data() + v.size());
    out.expansion.append(s(Eigen::Index(k)), vectors);
  }
  return out;
}

} // namespace btfx::compress
