#pragma once
// The one dense eigensolver of compression: Eigen's SelfAdjointEigenSolver, compiled once here for the
// mode projections (subspace.cpp, in float), the SVD baseline through its Gram matrix (svd_baseline.cpp) and the
// least-squares solves of the refinement (refine.cpp).
#include <functional>

#include <Eigen/Core>

namespace btfx::compress {

struct SymmetricEigen {
  Eigen::VectorXd values;  // descending
  Eigen::MatrixXd vectors; // column j belongs to values(j); its largest-magnitude component is positive
};

// The eigen decomposition of the symmetric matrix `a` (only its lower triangle is read).
SymmetricEigen symmetricEigen(const Eigen::MatrixXd& a);

// The eigen decomposition of a symmetric matrix formed in float (only its lower triangle is read), for
// choosing subspaces: solved in float (about 1.8x faster than double at 136 x 136), its values returned in
// double and its vectors orthonormalised in double (thin Householder QR), so projections onto them keep
// ||P a|| <= ||a|| to double round-off. Values carry float round-off, about 1e-7 of the largest per
// value: a subspace's discarded energy must be measured exactly afterwards (subspace.cpp does).
// `keep` picks how many leading vectors to return from the descending values.
SymmetricEigen symmetricEigenSingle(const Eigen::MatrixXf& a,
                                    const std::function<Eigen::Index(const Eigen::VectorXd& values)>& keep);

// The minimum-norm least-squares solution X of A X = B for a symmetric positive semidefinite A:
// eigenvalues below `relativeTolerance` times the largest count as zero (rank loss). A well-conditioned A
// is solved by Cholesky instead (the same, unique solution).
Eigen::MatrixXd solvePositiveSemidefinite(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double relativeTolerance = 1e-12);

} // namespace btfx::compress
