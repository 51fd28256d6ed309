#pragma once
// The one dense eigensolver of compression: Eigen's SelfAdjointEigenSolver, compiled once here for the
// mode projections (subspace.cpp), the SVD baseline through its Gram matrix (svd_baseline.cpp) and the
// least-squares solves of the refinement (refine.cpp).
#include <Eigen/Core>

namespace btfx::compress {

struct SymmetricEigen {
  Eigen::VectorXd values;  // descending
  Eigen::MatrixXd vectors; // column j belongs to values(j); its largest-magnitude component is positive
};

// The eigen decomposition of the symmetric matrix `a` (only its lower triangle is read).
SymmetricEigen symmetricEigen(const Eigen::MatrixXd& a);

// The minimum-norm least-squares solution X of A X = B for a symmetric positive semidefinite A:
// eigenvalues below `relativeTolerance` times the largest count as zero (rank loss). A well-conditioned A
// is solved by Cholesky instead (the same, unique solution).
Eigen::MatrixXd solvePositiveSemidefinite(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double relativeTolerance = 1e-12);

} // namespace btfx::compress
