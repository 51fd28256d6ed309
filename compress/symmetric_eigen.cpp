#include "compress/symmetric_eigen.h"

#include <Eigen/Eigenvalues>

namespace btfx::compress {

SymmetricEigen symmetricEigen(const Eigen::MatrixXd& a) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a); // ascending
  const Eigen::Index n = a.rows();
  SymmetricEigen out{Eigen::VectorXd(n), Eigen::MatrixXd(n, n)};
  for (Eigen::Index j = 0; j < n; ++j) {
    out.values(j) = eig.eigenvalues()(n - 1 - j);
    Eigen::VectorXd v = eig.eigenvectors().col(n - 1 - j);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    if (v(big) < 0) v = -v;
    out.vectors.col(j) = v;
  }
  return out;
}

Eigen::MatrixXd solvePositiveSemidefinite(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double relativeTolerance) {
  const SymmetricEigen e = symmetricEigen(a);
  const double floor = e.values.size() > 0 ? relativeTolerance * std::max(e.values(0), 0.0) : 0.0;
  Eigen::VectorXd inverse(e.values.size());
  for (Eigen::Index j = 0; j < e.values.size(); ++j) inverse(j) = e.values(j) > floor && e.values(j) > 0 ? 1.0 / e.values(j) : 0.0;
  return e.vectors * (inverse.asDiagonal() * (e.vectors.transpose() * b));
}

} // namespace btfx::compress
