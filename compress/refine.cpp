#include "compress/refine.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "compress/symmetric_eigen.h"

namespace btfx::compress {
namespace {

using Matrix = Eigen::MatrixXd;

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

} // namespace

double refineAls(const Tensor& a, Expansion& e, const RefineOptions& options) {
  const size_t d = a.order(), k = e.terms();
  double error = residualSquared(a, e, k);
  if (k == 0 || d < 2) return error;
  const double aSquared = squaredNorm(a.data);
  std::vector<Matrix> x(d);
  for (size_t m = 0; m < d; ++m) x[m] = factorMatrix(e, m);
  x[0] *= Eigen::Map<const Eigen::VectorXd>(e.alpha.data(), Eigen::Index(k)).asDiagonal(); // alpha into mode 0
  std::vector<double> c, scratch;
  for (size_t sweep = 0; sweep < options.maxSweeps; ++sweep) {
    const Expansion before = e;
    for (size_t m = 0; m < d; ++m) {
      // MTTKRP: column r = a contracted with every other mode's column r.
      Matrix rhs(Eigen::Index(a.dims[m]), Eigen::Index(k));
      std::vector<std::vector<double>> cols(d);
      for (size_t r = 0; r < k; ++r) {
        std::vector<const double*> ptrs(d);
        for (size_t q = 0; q < d; ++q) {
          cols[q].assign(x[q].col(Eigen::Index(r)).data(), x[q].col(Eigen::Index(r)).data() + a.dims[q]);
          ptrs[q] = cols[q].data();
        }
        c.resize(a.dims[m]);
        contractAllBut(a, ptrs, m, c, scratch);
        rhs.col(Eigen::Index(r)) = Eigen::Map<const Eigen::VectorXd>(c.data(), Eigen::Index(c.size()));
      }
      Matrix gram = Matrix::Ones(Eigen::Index(k), Eigen::Index(k));
      for (size_t q = 0; q < d; ++q)
        if (q != m) gram = gram.cwiseProduct(x[q].transpose() * x[q]);
      // Gram is symmetric positive semidefinite: the minimum-norm solution handles rank loss.
      x[m] = solvePositiveSemidefinite(gram, rhs.transpose()).transpose();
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
    const double next = residualSquared(a, e, k);
    if (!(next <= error)) { // a sweep that does not help (round-off, rank loss): keep the better one
      e = before;
      break;
    }
    const bool settled = error - next < options.tolerance * aSquared;
    error = next;
    if (settled) break;
  }
  sortByAlpha(e);
  return error;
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
