#include "compress/refine.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "compress/symmetric_eigen.h"

namespace btfx::compress {
namespace {

using Matrix = Eigen::MatrixXd;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Column r of the returned matrix = factor r of mode m.
Matrix factorMatrix(const Expansion& e, size_t m) {
  Matrix x(Eigen::Index(e.dims[m]), Eigen::Index(e.terms()));
  for (size_t r = 0; r < e.terms(); ++r)
    for (size_t i = 0; i < e.dims[m]; ++i) x(Eigen::Index(i), Eigen::Index(r)) = e.factors[m][r * e.dims[m] + i];
  return x;
}

void storeNormalised(Expansion& e, const std::vector<Matrix>& x) {
  for (size_t r = 0; r < e.terms(); ++r) {
    double alpha = 1;
    for (size_t m = 0; m < e.order(); ++m) {
      const double n = x[m].col(Eigen::Index(r)).norm();
      alpha *= n;
      for (size_t i = 0; i < e.dims[m]; ++i)
        e.factors[m][r * e.dims[m] + i] = n > 0 ? x[m](Eigen::Index(i), Eigen::Index(r)) / n : 0.0;
    }
    e.alpha[r] = alpha;
  }
}

void sortByAlpha(Expansion& e) {
  std::vector<size_t> order(e.terms());
  for (size_t r = 0; r < order.size(); ++r) order[r] = r;
  std::stable_sort(order.begin(), order.end(), [&](size_t p, size_t q) { return e.alpha[p] > e.alpha[q]; });
  Expansion s(e.dims);
  std::vector<std::vector<double>> v(e.order());
  for (size_t r : order) {
    for (size_t m = 0; m < e.order(); ++m) {
      const auto f = e.factor(m, r);
      v[m].assign(f.begin(), f.end());
    }
    s.append(e.alpha[r], v);
  }
  e = std::move(s);
}

// The Khatri-Rao product of modes [from, to): row (i_from, ..., i_{to-1}) (the last index fastest, as the
// tensor's layout), column r = prod_q x[q](i_q, r). One row of ones when the range is empty.
RowMatrix khatriRao(const std::vector<Matrix>& x, size_t from, size_t to, Eigen::Index k) {
  RowMatrix kr = RowMatrix::Ones(1, k);
  for (size_t q = from; q < to; ++q) {
    const Eigen::Index n = x[q].rows();
    RowMatrix next(kr.rows() * n, k);
    for (Eigen::Index p = 0; p < kr.rows(); ++p)
      for (Eigen::Index i = 0; i < n; ++i) next.row(p * n + i) = kr.row(p).cwiseProduct(x[q].row(i));
    kr = std::move(next);
  }
  return kr;
}

// MTTKRP for mode m: column r = a contracted with every other mode's column r. The tensor is viewed as a
// (left x n x right) block, left and right the products of the earlier and later modes; one matrix product
// with the Khatri-Rao product of the larger side, then the smaller side folded in. Costs |a| k
// multiply-adds like k separate contractions, but as one cache-blocked, vectorised GEMM.
Matrix mttkrp(const Tensor& a, const std::vector<Matrix>& x, size_t m) {
  const Eigen::Index k = x[0].cols(), n = Eigen::Index(a.dims[m]);
  Eigen::Index left = 1, right = 1;
  for (size_t q = 0; q < m; ++q) left *= Eigen::Index(a.dims[q]);
  for (size_t q = m + 1; q < a.order(); ++q) right *= Eigen::Index(a.dims[q]);
  Matrix rhs = Matrix::Zero(n, k);
  if (right >= left) {
    const Eigen::Map<const RowMatrix> unfolded(a.data.data(), left * n, right);
    const Matrix b = unfolded * khatriRao(x, m + 1, a.order(), k); // (left n) x k
    const RowMatrix kl = khatriRao(x, 0, m, k);
    for (Eigen::Index p = 0; p < left; ++p) rhs += b.middleRows(p * n, n) * kl.row(p).asDiagonal();
  } else {
    const Eigen::Map<const RowMatrix> unfolded(a.data.data(), left, n * right);
    const RowMatrix b = khatriRao(x, 0, m, k).transpose() * unfolded; // k x (n right)
    const RowMatrix kr = khatriRao(x, m + 1, a.order(), k);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index q = 0; q < right; ++q) rhs.row(i) += b.col(i * right + q).transpose().cwiseProduct(kr.row(q));
  }
  return rhs;
}

} // namespace

double refineAls(const Tensor& a, Expansion& e, const RefineOptions& options) {
  const size_t d = a.order(), k = e.terms();
  double error = residualSquared(a, e, k);
  if (k == 0 || d < 2) return error;
  const double aSquared = squaredNorm(a.data);
  std::vector<Matrix> x(d);
  for (size_t m = 0; m < d; ++m) x[m] = factorMatrix(e, m);
  x[0] *= Eigen::Map<const Eigen::VectorXd>(e.alpha.data(), Eigen::Index(k)).asDiagonal(); // alpha into mode 0
  for (size_t sweep = 0; sweep < options.maxSweeps; ++sweep) {
    const Expansion before = e;
    double next = 0;
    for (size_t m = 0; m < d; ++m) {
      const Matrix rhs = mttkrp(a, x, m);
      Matrix gram = Matrix::Ones(Eigen::Index(k), Eigen::Index(k));
      for (size_t q = 0; q < d; ++q)
        if (q != m) gram = gram.cwiseProduct(x[q].transpose() * x[q]);
      // Gram is symmetric positive semidefinite: the minimum-norm solution handles rank loss.
      x[m] = solvePositiveSemidefinite(gram, rhs.transpose()).transpose();
      // After the sweep's last mode, ||a - x||^2 = ||a||^2 - 2 <a, x> + ||x||^2 from the same products:
      // <a, x> = sum_r rhs_r . x_r and ||x||^2 = sum (gram o x^T x). No pass over the tensor; the error
      // returned at the end is recomputed from the residual.
      if (m + 1 == d)
        next = aSquared - 2 * rhs.cwiseProduct(x[m]).sum() + gram.cwiseProduct(x[m].transpose() * x[m]).sum();
      // Keep the scale in the last updated mode only: normalise the others.
      for (size_t q = 0; q < d; ++q)
        if (q != m)
          for (Eigen::Index r = 0; r < Eigen::Index(k); ++r) {
            const double n = x[q].col(r).norm();
            if (n > 0) {
              x[q].col(r) /= n;
              x[m].col(r) *= n;
            }
          }
    }
    storeNormalised(e, x);
    if (!(next <= error)) { // a sweep that does not help (round-off, rank loss): keep the better one
      e = before;
      break;
    }
    const bool settled = error - next < options.tolerance * aSquared;
    error = next;
    if (settled) break;
  }
  sortByAlpha(e);
  return residualSquared(a, e, k);
}

double refineToFewestTerms(const Tensor& a, Expansion& e, double targetSquared, const RefineOptions& options) {
  const Expansion greedy = e;
  size_t lo = 0, hi = greedy.terms(); // hi meets the target (greedy did), lo does not (unless 0 does)
  Expansion best = greedy;
  double bestError = refineAls(a, best, options);
  if (bestError > targetSquared) {
    e = best;
    return bestError;
  }
  if (squaredNorm(a.data) <= targetSquared) hi = 0;
  while (lo + 1 < hi) {
    const size_t mid = (lo + hi) / 2;
    Expansion trial = greedy;
    trial.truncate(mid);
    const double err = refineAls(a, trial, options);
    if (err <= targetSquared) {
      hi = mid;
      best = std::move(trial);
      bestError = err;
    } else {
      lo = mid;
    }
  }
  if (hi == 0) {
    best = Expansion(a.dims);
    bestError = squaredNorm(a.data);
  }
  e = std::move(best);
  return bestError;
}

} // namespace btfx::compress
