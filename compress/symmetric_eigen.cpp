#include "compress/symmetric_eigen.h"

#include <algorithm>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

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

SymmetricEigen symmetricEigenSingle(const Eigen::MatrixXf& a,
                                    const std::function<Eigen::Index(const Eigen::VectorXd& values)>& keep) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> eig(a); // ascending
  const Eigen::Index n = a.rows();
  SymmetricEigen out{Eigen::VectorXd(n), Eigen::MatrixXd()};
  for (Eigen::Index j = 0; j < n; ++j) out.values(j) = double(eig.eigenvalues()(n - 1 - j));
  const Eigen::Index vectors = std::clamp<Eigen::Index>(keep(out.values), 0, n);
  if (vectors == 0) return out;
  Eigen::MatrixXd v(n, vectors);
  for (Eigen::Index j = 0; j < vectors; ++j) v.col(j) = eig.eigenvectors().col(n - 1 - j).cast<double>();
  // Q's leading columns span the same nested subspaces, up to sign, which is then fixed as
  // symmetricEigen fixes it.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
  out.vectors = qr.householderQ() * Eigen::MatrixXd::Identity(n, vectors);
  for (Eigen::Index j = 0; j < vectors; ++j) {
    Eigen::Index big = 0;
    out.vectors.col(j).cwiseAbs().maxCoeff(&big);
    if (out.vectors(big, j) < 0) out.vectors.col(j) = -out.vectors.col(j);
  }
  return out;
}

Eigen::MatrixXd solvePositiveSemidefinite(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double relativeTolerance) {
  // A well-conditioned A has one solution: a Cholesky factorisation finds it at a tenth of an eigen
  // decomposition's cost. Each pivot L_ii^2 is at least the smallest eigenvalue's scale in practice; the
  // factorisation is trusted only when every pivot stays far (1e3 times) above the rank-loss floor.
  const Eigen::LLT<Eigen::MatrixXd> llt(a);
  if (llt.info() == Eigen::Success) {
    double largest = 0, smallestPivot = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      largest = std::max(largest, a(i, i));
      smallestPivot = std::min(smallestPivot, llt.matrixLLT()(i, i) * llt.matrixLLT()(i, i));
    }
    if (smallestPivot > 1e3 * relativeTolerance * largest) return llt.solve(b);
  }
  const SymmetricEigen e = symmetricEigen(a);
  const double floor = e.values.size() > 0 ? relativeTolerance * std::max(e.values(0), 0.0) : 0.0;
  Eigen::VectorXd inverse(e.values.size());
  for (Eigen::Index j = 0; j < e.values.size(); ++j) inverse(j) = e.values(j) > floor && e.values(j) > 0 ? 1.0 / e.values(j) : 0.0;
  return e.vectors * (inverse.asDiagonal() * (e.vectors.transpose() * b));
}

} // namespace btfx::compress
