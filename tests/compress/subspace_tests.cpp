#include <doctest/doctest.h>

#include <cmath>

#include <Eigen/Core>

#include "compress/subspace.h"
#include "compress/symmetric_eigen.h"
#include "test_tensors.h"

using namespace btfx::compress;

TEST_CASE("the float eigensolver's vectors are orthonormal in double and its values agree with double's") {
  // A 136 x 136 Gram of a spectrum falling by 1e-4 over its length, like a texel mode's.
  uint64_t s = 61;
  const Eigen::Index n = 136, cols = 400;
  Eigen::MatrixXd x(n, cols);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) x(i, j) = std::exp(-0.07 * double(i)) * test::pseudoRandom(s);
  const Eigen::MatrixXd g = x * x.transpose();
  const SymmetricEigen exact = symmetricEigen(g);
  const SymmetricEigen single = symmetricEigenSingle(g.cast<float>(), [](const Eigen::VectorXd&) { return Eigen::Index(40); });
  REQUIRE(single.vectors.cols() == 40);
  const Eigen::MatrixXd gram = single.vectors.transpose() * single.vectors;
  CHECK((gram - Eigen::MatrixXd::Identity(40, 40)).cwiseAbs().maxCoeff() < 1e-13);
  // Float round-off: about 1e-7 of the largest value, times the size.
  CHECK((single.values - exact.values).cwiseAbs().maxCoeff() < 136 * 1.2e-7 * exact.values(0));
  for (Eigen::Index j = 0; j < 40; ++j) {
    CAPTURE(j);
    Eigen::Index big = 0;
    single.vectors.col(j).cwiseAbs().maxCoeff(&big);
    CHECK(single.vectors(big, j) > 0);
    // The leading values are well separated here, so each vector is double's to float accuracy.
    if (j < 10) CHECK(single.vectors.col(j).dot(exact.vectors.col(j)) > 1 - 1e-6);
  }
  const SymmetricEigen none = symmetricEigenSingle(g.cast<float>(), [](const Eigen::VectorXd&) { return Eigen::Index(0); });
  CHECK(none.vectors.cols() == 0);
  CHECK(none.values.size() == n);
}

TEST_CASE("the projection finds a low multilinear rank and measures its truncation to float round-off") {
  // Rank (5, 4, 6) structure plus noise 1e-4 of it: the projection keeps exactly those ranks, and the
  // truncation it reports is the energy outside the subspaces to the float projection's round-off.
  uint64_t s = 67;
  const std::vector<size_t> dims = {40, 24, 30}, ranks = {5, 4, 6};
  std::vector<std::vector<std::vector<double>>> bases;
  for (size_t m = 0; m < 3; ++m) bases.push_back(test::orthonormal(dims[m], ranks[m], s));
  Tensor a(dims);
  for (size_t i = 0; i < ranks[0]; ++i)
    for (size_t j = 0; j < ranks[1]; ++j)
      for (size_t k = 0; k < ranks[2]; ++k) {
        const double c = test::pseudoRandom(s) + (i == j && j == k ? 3.0 : 0.0);
        for (size_t p = 0; p < dims[0]; ++p)
          for (size_t q = 0; q < dims[1]; ++q)
            for (size_t r = 0; r < dims[2]; ++r)
              a.data[(p * dims[1] + q) * dims[2] + r] += c * bases[0][i][p] * bases[1][j][q] * bases[2][k][r];
      }
  const double signal = squaredNorm(a.data);
  for (double& v : a.data) v += 1e-4 * std::sqrt(signal / double(a.size())) * test::pseudoRandom(s);
  const double total = squaredNorm(a.data);
  // Noise energy is about 1e-8 of the total: a budget of 1e-6 of it discards the noise, never structure.
  const SubspaceProjection p = projectLeadingSubspaces(a, 1e-6 * total);
  CHECK(p.core.dims == ranks);
  CHECK(p.truncationSquared == std::max(total - squaredNorm(p.core.data), 0.0));
  // The energy outside the subspaces, in double: A minus its projection P(A) = core x_m B_m.
  Tensor back = a;
  for (size_t i = 0; i < ranks[0]; ++i)
    for (size_t j = 0; j < ranks[1]; ++j)
      for (size_t k = 0; k < ranks[2]; ++k) {
        const double c = p.core.data[(i * ranks[1] + j) * ranks[2] + k];
        for (size_t q0 = 0; q0 < dims[0]; ++q0)
          for (size_t q1 = 0; q1 < dims[1]; ++q1)
            for (size_t q2 = 0; q2 < dims[2]; ++q2)
              back.data[(q0 * dims[1] + q1) * dims[2] + q2] -= c * p.bases[0][q0 * ranks[0] + i] *
                                                               p.bases[1][q1 * ranks[1] + j] * p.bases[2][q2 * ranks[2] + k];
      }
  const double outside = squaredNorm(back.data);
  CHECK(outside < 1e-6 * total);
  CHECK(std::abs(p.truncationSquared - outside) < 1e-6 * total); // float round-off of ||core||^2
  for (size_t m = 0; m < 3; ++m) {
    CAPTURE(m);
    Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> b(
        p.bases[m].data(), Eigen::Index(dims[m]), Eigen::Index(ranks[m]));
    CHECK((b.transpose() * b - Eigen::MatrixXd::Identity(Eigen::Index(ranks[m]), Eigen::Index(ranks[m]))).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("the first mode's projection skips all-zero columns (missing textures) and loses nothing by it") {
  // Mode 0 of rank 5 against 24 x 30 full-rank columns, 60% of which are exactly zero, as a raw
  // database's missing textures are after DC separation. The projection must find the same rank and
  // subspace, keep the zero columns zero, and measure its truncation as before.
  uint64_t s = 71;
  const std::vector<size_t> dims = {40, 24, 30};
  const size_t rest = dims[1] * dims[2], rank = 5;
  const std::vector<std::vector<double>> basis = test::orthonormal(dims[0], rank, s);
  std::vector<uint8_t> zero(rest);
  for (size_t j = 0; j < rest; ++j) zero[j] = test::pseudoRandom(s) < 0.2; // uniform in [-1, 1): 60% zero
  Tensor a(dims);
  for (size_t j = 0; j < rest; ++j) {
    if (zero[j]) continue;
    for (size_t i = 0; i < rank; ++i) {
      const double c = test::pseudoRandom(s) * double(rank - i);
      for (size_t p = 0; p < dims[0]; ++p) a.data[p * rest + j] += c * basis[i][p];
    }
  }
  const double signal = squaredNorm(a.data);
  for (size_t p = 0; p < dims[0]; ++p)
    for (size_t j = 0; j < rest; ++j)
      if (!zero[j]) a.data[p * rest + j] += 1e-4 * std::sqrt(signal / double(a.size())) * test::pseudoRandom(s);
  const double total = squaredNorm(a.data);
  const SubspaceProjection p = projectLeadingSubspaces(a, 1e-6 * total);
  REQUIRE(p.core.dims[0] == rank);
  CHECK(p.bases[1].empty());
  CHECK(p.bases[2].empty());
  for (size_t i = 0; i < rank; ++i)
    for (size_t j = 0; j < rest; ++j)
      if (zero[j]) CHECK(p.core.data[i * rest + j] == 0.0);
  // The found subspace is the true one: B_true^T B_found has singular values 1 (to float accuracy).
  Eigen::MatrixXd truth = Eigen::MatrixXd::Zero(Eigen::Index(dims[0]), Eigen::Index(rank));
  for (size_t i = 0; i < rank; ++i)
    for (size_t q = 0; q < dims[0]; ++q) truth(Eigen::Index(q), Eigen::Index(i)) = basis[i][q];
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> found(
      p.bases[0].data(), Eigen::Index(dims[0]), Eigen::Index(rank));
  const Eigen::MatrixXd overlap = truth.transpose() * found;
  CHECK((overlap.transpose() * overlap - Eigen::MatrixXd::Identity(Eigen::Index(rank), Eigen::Index(rank))).cwiseAbs().maxCoeff() < 1e-6);
  // The truncation is the energy outside the subspace, measured in double.
  double outside = 0;
  for (size_t j = 0; j < rest; ++j) {
    Eigen::VectorXd column = Eigen::VectorXd::Zero(Eigen::Index(dims[0]));
    for (size_t q = 0; q < dims[0]; ++q) column(Eigen::Index(q)) = a.data[q * rest + j];
    outside += (column - found * (found.transpose() * column)).squaredNorm();
  }
  CHECK(outside < 1e-6 * total);
  CHECK(std::abs(p.truncationSquared - outside) < 1e-6 * total);
}
