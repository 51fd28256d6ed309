#include "compress/power_method.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

#include <Eigen/Core>

namespace btfx::compress {
namespace {

// A contraction below this fraction of the residual's norm is round-off (a start vector orthogonal to
// everything that is left, e.g. a constant texel vector after DC separation), not a direction.
constexpr double kDegenerateContraction = 1e-10;
// Residual energy below this fraction of the data's is round-off left by DC separation or deflation.
constexpr double kRoundoffEnergy = 1e-26;
// A term whose energy is below this fraction of the data's is round-off, not structure.
constexpr double kNegligibleTerm = 1e-24;
// Fresh start vectors tried after a degenerate one before the expansion gives up.
constexpr int kMaxRestarts = 4;

uint64_t splitmix(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void normalise(std::vector<double>& v) {
  const double n = std::sqrt(squaredNorm(v));
  for (double& x : v) x /= n;
}

void startVector(std::vector<double>& v, PowerStart start, uint64_t seed, size_t term, int restart,
                 size_t mode) {
  if (start == PowerStart::Constant && restart == 0) {
    std::fill(v.begin(), v.end(), 1.0);
  } else {
    uint64_t state = seed ^ (term * 0x100000001B3ULL) ^ (uint64_t(restart) << 40) ^ (uint64_t(mode) << 56);
    for (double& x : v) x = double(splitmix(state) >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  }
  normalise(v);
}

// Gauss-Seidel power updates (HOPM) of one rank-1 term of the residual t - e, from the start vectors
// in x; returns alpha, or nullopt when a contraction is round-off (a degenerate start).
class Hopm {
public:
  Hopm(const Tensor& t, const Expansion& e) : t_(t), e_(e), dots_(t.order()) {
    for (auto& d : dots_) d.setZero(Eigen::Index(e.terms()));
  }

  void refreshDots(const std::vector<std::vector<double>>& x) {
    for (size_t m = 0; m < t_.order(); ++m) refreshDots(x, m);
  }

  // Contraction of the residual with every mode's vector but m's, into c; returns its norm. The earlier
  // terms' share is one small matrix-vector product: c -= X_m g, g_r = alpha_r prod_{k != m} x_r^k . x^k.
  double contract(const std::vector<std::vector<double>>& x, size_t m, std::vector<double>& c) {
    std::vector<const double*> ptrs(t_.order());
    for (size_t k = 0; k < t_.order(); ++k) ptrs[k] = x[k].data();
    c.resize(t_.dims[m]);
    contractAllBut(t_, ptrs, m, c, scratch_);
    Eigen::Map<Eigen::VectorXd> cv(c.data(), Eigen::Index(c.size()));
    if (e_.terms() > 0) {
      g_ = Eigen::Map<const Eigen::VectorXd>(e_.alpha.data(), Eigen::Index(e_.terms()));
      for (size_t k = 0; k < t_.order(); ++k)
        if (k != m) g_.array() *= dots_[k].array();
      cv.noalias() -= factors(m) * g_;
    }
    return cv.norm();
  }

  // Sets x[m] to the normalised contraction; returns its norm, or 0 when it is degenerate.
  double update(std::vector<std::vector<double>>& x, size_t m, double floor) {
    const double n = contract(x, m, c_);
    if (!(n > floor)) return 0;
    for (size_t i = 0; i < c_.size(); ++i) x[m][i] = c_[i] / n;
    refreshDots(x, m);
    return n;
  }

  // Sweeps over modes `first`.. until alpha settles; counts sweeps into `iterations`.
  std::optional<double> run(std::vector<std::vector<double>>& x, size_t first, size_t maxIterations,
                            double tolerance, double floor, size_t& iterations, bool& converged) {
    double alpha = 0, previous = 0;
    converged = false;
    for (size_t it = 0; it < maxIterations; ++it) {
      ++iterations;
      for (size_t m = first; m < t_.order(); ++m) {
        alpha = update(x, m, floor);
        if (alpha == 0) return std::nullopt;
      }
      if (std::abs(alpha - previous) <= tolerance * alpha) {
        converged = true;
        break;
      }
      previous = alpha;
    }
    return alpha;
  }

private:
  // Mode m's factors of the earlier terms as a dims[m] x terms matrix (term-major storage = columns).
  Eigen::Map<const Eigen::MatrixXd> factors(size_t m) const {
    return {e_.factors[m].data(), Eigen::Index(t_.dims[m]), Eigen::Index(e_.terms())};
  }
  void refreshDots(const std::vector<std::vector<double>>& x, size_t m) {
    if (e_.terms() == 0) return;
    dots_[m].noalias() = factors(m).transpose() * Eigen::Map<const Eigen::VectorXd>(x[m].data(), Eigen::Index(x[m].size()));
  }

  const Tensor& t_;
  const Expansion& e_;
  std::vector<Eigen::VectorXd> dots_; // dots_[m][r] = x_r^m . x^m for earlier terms r
  Eigen::VectorXd g_;
  std::vector<double> c_, scratch_;
};

// m = t x_0 u: contracts mode 0 with one vector (one pass over t); m keeps its storage between calls.
void contractFirstMode(const Tensor& t, const std::vector<double>& u, Tensor& m) {
  m.dims.assign(t.dims.begin() + 1, t.dims.end());
  const size_t rest = t.size() / t.dims[0];
  m.data.resize(rest);
  if (!t.single.empty()) {
    using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Eigen::Map<const RowMatrixF> mat(t.single.data(), Eigen::Index(t.dims[0]), Eigen::Index(rest));
    const Eigen::VectorXf uf = Eigen::Map<const Eigen::VectorXd>(u.data(), Eigen::Index(u.size())).cast<float>();
    thread_local Eigen::VectorXf partial;
    partial.noalias() = mat.transpose() * uf;
    Eigen::Map<Eigen::VectorXd>(m.data.data(), Eigen::Index(rest)) = partial.cast<double>();
    return;
  }
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> mat(
      t.data.data(), Eigen::Index(t.dims[0]), Eigen::Index(rest));
  Eigen::Map<Eigen::VectorXd>(m.data.data(), Eigen::Index(rest)).noalias() =
      mat.transpose() * Eigen::Map<const Eigen::VectorXd>(u.data(), Eigen::Index(u.size()));
}

// Inner solves run to a tighter tolerance than the outer loop so that the outer alpha is monotone.
constexpr double kInnerToleranceFactor = 0.01;
constexpr size_t kInnerMaxIterations = 100;

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// Each explicit inner iteration costs a quarter of an implicit one, so it may run longer.
constexpr size_t kMatrixMaxIterations = 4 * kInnerMaxIterations;

// The 3D case's inner problem: the leading singular pair of the deflated matrix
//   M' = M - sum_r w_r y_r z_r^T,
// by the same alternating power updates (y from z, then z from y) as Hopm on M with the earlier terms
// deflated implicitly, but with M' formed once (one small matrix product) so that each inner iteration
// is two plain matrix-vector products instead of two contractions plus two deflation corrections
// (the inner iterations were most of the expansion's time). Returns the last norm, 0
// when a contraction is round-off.
class DeflatedMatrixPower {
public:
  double run(const Tensor& m, const Expansion& inner, std::vector<double>& y, std::vector<double>& z,
             double tolerance, double floor) {
    const auto n1 = Eigen::Index(m.dims[0]), n2 = Eigen::Index(m.dims[1]), k = Eigen::Index(inner.terms());
    mp_ = Eigen::Map<const RowMatrix>(m.data.data(), n1, n2);
    if (k > 0) {
      const Eigen::Map<const Eigen::MatrixXd> ys(inner.factors[0].data(), n1, k), zs(inner.factors[1].data(), n2, k);
      const Eigen::Map<const Eigen::VectorXd> w(inner.alpha.data(), k);
      weighted_.noalias() = ys * w.asDiagonal();
      mp_.noalias() -= weighted_ * zs.transpose();
    }
    Eigen::Map<Eigen::VectorXd> yv(y.data(), n1), zv(z.data(), n2);
    double sigma = 0, previous = 0;
    for (size_t it = 0; it < kMatrixMaxIterations; ++it) {
      tmp1_.noalias() = mp_ * zv;
      const double ny = tmp1_.norm();
      if (!(ny > floor)) return 0;
      yv = tmp1_ / ny;
      tmp2_.noalias() = mp_.transpose() * yv;
      sigma = tmp2_.norm();
      if (!(sigma > floor)) return 0;
      zv = tmp2_ / sigma;
      if (std::abs(sigma - previous) <= tolerance * sigma) break;
      previous = sigma;
    }
    return sigma;
  }

private:
  RowMatrix mp_;
  Eigen::MatrixXd weighted_;
  Eigen::VectorXd tmp1_, tmp2_;
};

// One term by alternating optimisation: u (mode 0) from the other modes' vectors, then every other
// mode jointly given u, by HOPM on the small tensor (t - e) x_0 u, whose earlier terms carry weights
// alpha_r (u_r . u). Each outer iteration costs two passes over t instead of one per mode.
struct TermSearch {
  const Tensor& a;
  const Expansion& e;
  const PowerOptions& options;
  PowerStats& stats;
  std::vector<std::vector<double>> x;
  DeflatedMatrixPower matrixPower;

  TermSearch(const Tensor& tensor, const Expansion& expansion, const PowerOptions& o, PowerStats& s)
      : a(tensor), e(expansion), options(o), stats(s), x(tensor.order()) {
    for (size_t m = 0; m < a.order(); ++m) x[m].resize(a.dims[m]);
  }

  // `term` numbers the start vectors (the expansion's size when deflation is implicit).
  std::optional<double> run(double residualNorm, size_t term) {
    const size_t d = a.order();
    const double floor = kDegenerateContraction * residualNorm;
    for (int restart = 0; restart <= kMaxRestarts; ++restart) {
      for (size_t m = 0; m < d; ++m) startVector(x[m], options.start, options.seed, term, restart, m);
      Hopm outer(a, e);
      outer.refreshDots(x);
      bool converged = false;
      std::optional<double> alpha;
      if (d <= 2) {
        alpha = outer.run(x, 0, options.maxIterations, options.tolerance, floor, stats.iterations, converged);
      } else {
        alpha = outer.update(x, 0, floor);
        double previous = 0;
        Tensor m;
        Expansion inner(std::vector<size_t>(a.dims.begin() + 1, a.dims.end()));
        for (size_t k = 1; k < d; ++k) inner.factors[k - 1] = e.factors[k];
        inner.alpha.resize(e.terms());
        std::vector<std::vector<double>> y(x.begin() + 1, x.end());
        for (size_t it = 0; it < options.maxIterations && *alpha > 0; ++it) {
          ++stats.iterations;
          // The other modes given u: HOPM on M = (a - e) x_0 u, whose earlier terms weigh alpha_r (u_r . u).
          contractFirstMode(a, x[0], m);
          for (size_t r = 0; r < e.terms(); ++r) inner.alpha[r] = e.alpha[r] * dot(e.factor(0, r), x[0]);
          for (size_t k = 1; k < d; ++k) y[k - 1] = x[k];
          if (d == 3) {
            if (matrixPower.run(m, inner, y[0], y[1], options.tolerance * kInnerToleranceFactor, floor) == 0) {
              alpha = 0.0;
              break;
            }
          } else {
            Hopm solve(m, inner);
            solve.refreshDots(y);
            size_t innerIterations = 0;
            bool innerConverged = false;
            if (!solve.run(y, 0, kInnerMaxIterations, options.tolerance * kInnerToleranceFactor, floor,
                           innerIterations, innerConverged)) {
              alpha = 0.0;
              break;
            }
          }
          for (size_t k = 1; k < d; ++k) x[k] = y[k - 1];
          outer.refreshDots(x);
          alpha = outer.update(x, 0, floor);
          if (std::abs(*alpha - previous) <= options.tolerance * *alpha) {
            converged = true;
            break;
          }
          previous = *alpha;
        }
        if (*alpha == 0) alpha.reset();
      }
      if (!alpha) {
        ++stats.restarts;
        continue;
      }
      if (!converged) ++stats.nonConverged;
      return alpha;
    }
    return std::nullopt;
  }
};

// ||a - e||^2 from inner products, for an expansion handed in with terms already in it.
double gramResidual(const Tensor& a, const Expansion& e, double aSquared) {
  const size_t d = a.order();
  double cross = 0, self = 0;
  std::vector<double> c, scratch;
  for (size_t r = 0; r < e.terms(); ++r) {
    std::vector<const double*> ptrs(d);
    for (size_t m = 0; m < d; ++m) ptrs[m] = e.factors[m].data() + r * e.dims[m];
    c.resize(a.dims[0]);
    contractAllBut(a, ptrs, 0, c, scratch);
    cross += e.alpha[r] * dot(c, e.factor(0, r));
    for (size_t s = 0; s < e.terms(); ++s) {
      double p = e.alpha[r] * e.alpha[s];
      for (size_t m = 0; m < d; ++m) p *= dot(e.factor(m, r), e.factor(m, s));
      self += p;
    }
  }
  return aSquared - 2 * cross + self;
}

// Orders terms by decreasing alpha (paper eq. 2: alpha_r >= alpha_s for r < s). The greedy pass may
// meet a smaller local maximum first; the sum is unchanged.
void sortTerms(Expansion& e) {
  std::vector<size_t> order(e.terms());
  for (size_t r = 0; r < order.size(); ++r) order[r] = r;
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return e.alpha[x] > e.alpha[y]; });
  Expansion sorted(e.dims);
  std::vector<std::vector<double>> v(e.order());
  for (size_t r : order) {
    for (size_t m = 0; m < e.order(); ++m) {
      const std::span<const double> f = e.factor(m, r);
      v[m].assign(f.begin(), f.end());
    }
    sorted.append(e.alpha[r], v);
  }
  e = std::move(sorted);
}

// Float searches of order >= 3 deflate an explicit float copy of the residual once per term
// (one pass over it) instead of correcting every contraction for every earlier term; the implicit form's
// corrections and its deflated inner matrix grew with the term count and took a third of the search.
// The float residual carries rounding of about 1e-7 of the data's scale per term, far below any rule's
// target, and the rule is checked on the exact residual after quantisation (channel_compressor).
double expandExplicit(const Tensor& a, double targetSquared, size_t maxTerms, const PowerOptions& options,
                      Expansion& e, PowerStats& stats) {
  const double aSquared = squaredNorm(a.data);
  Tensor r;
  r.dims = a.dims;
  double residual = aSquared;
  if (e.terms() > 0) {
    Tensor exact;
    exact.dims = a.dims;
    exact.data = a.data;
    accumulate(e, e.terms(), -1.0, exact);
    residual = squaredNorm(exact.data);
    r.single.assign(exact.data.begin(), exact.data.end());
  } else {
    r.single = a.single;
  }
  const Expansion none(a.dims); // deflation is in r
  TermSearch search(r, none, options, stats);
  const size_t n0 = a.dims[0], rest = a.size() / n0;
  Eigen::VectorXf tail; // alpha times the outer product of modes 1..d-1
  std::vector<double> kron(rest);
  using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMatrixF> rm(r.single.data(), Eigen::Index(n0), Eigen::Index(rest));
  while (e.terms() < maxTerms && residual > targetSquared && residual > kRoundoffEnergy * aSquared) {
    const std::optional<double> alpha = search.run(std::sqrt(std::max(residual, 0.0)), e.terms());
    if (!alpha || *alpha * *alpha <= kNegligibleTerm * aSquared) break;
    e.append(*alpha, search.x);
    residual -= *alpha * *alpha;
    kron[0] = *alpha;
    size_t len = 1;
    for (size_t m = 1; m < a.order(); ++m) len = outerProductInPlace(kron.data(), len, search.x[m]);
    tail = Eigen::Map<const Eigen::VectorXd>(kron.data(), Eigen::Index(rest)).cast<float>();
    const Eigen::VectorXf u = Eigen::Map<const Eigen::VectorXd>(search.x[0].data(), Eigen::Index(n0)).cast<float>();
    rm.noalias() -= u * tail.transpose();
  }
  sortTerms(e);
  return std::max(residual, 0.0);
}

} // namespace

double expandPowerMethod(const Tensor& a, double targetSquared, size_t maxTerms, const PowerOptions& options,
                         Expansion& e, PowerStats& stats) {
  assert(a.order() >= 1 && e.dims == a.dims);
  if (a.order() >= 3 && !a.single.empty()) return expandExplicit(a, targetSquared, maxTerms, options, e, stats);
  const double aSquared = squaredNorm(a.data);
  double residual = e.terms() ? gramResidual(a, e, aSquared) : aSquared;
  TermSearch search(a, e, options, stats);
  while (e.terms() < maxTerms && residual > targetSquared && residual > kRoundoffEnergy * aSquared) {
    const std::optional<double> alpha = search.run(std::sqrt(std::max(residual, 0.0)), e.terms());
    // A term this small is round-off: the running residual (a norm identity) cancels near exhaustion,
    // so it can stay above the round-off floor after the data is spent.
    if (!alpha || *alpha * *alpha <= kNegligibleTerm * aSquared) break;
    e.append(*alpha, search.x);
    residual -= *alpha * *alpha;
  }
  sortTerms(e);
  return std::max(residual, 0.0);
}

} // namespace btfx::compress
