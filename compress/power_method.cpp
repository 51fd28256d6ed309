#include "compress/power_method.h"

#include "compress/fused_contraction.h"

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
// The fused search stops a term before its pass when sigma_k settles against a_{k-1} within this share of
// the tolerance: at the full tolerance the earlier stop cost 0.4% more terms on the Table 2 data, at half
// of it 0.1% (measured), for a tenth fewer passes.
constexpr double kSigmaTolerance = 0.5;
// The fused search's momentum on u between outer iterations: 0.4 took the Table 2 data from 6.0 to 5.3
// iterations a term at the same terms (51.47 -> 51.48), and the post box database from 5.6 to 5.0
// (12.60 -> 12.58 terms); 0.6 and 0.8 cost 0.2-0.5% more terms (measured).
constexpr double kMomentum = 0.4;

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
    return leadingPair<double>(mp_, Eigen::Map<Eigen::VectorXd>(y.data(), n1), Eigen::Map<Eigen::VectorXd>(z.data(), n2),
                               tolerance, floor, tmp1_, tmp2_);
  }

  // The same on a matrix given in float (the fused search's M): float products, double vectors out.
  double runSingle(const float* m, size_t n1, size_t n2, std::vector<double>& y, std::vector<double>& z,
                   double tolerance, double floor) {
    using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Map<const RowMatrixF> mf(m, Eigen::Index(n1), Eigen::Index(n2));
    yF_ = Eigen::Map<const Eigen::VectorXd>(y.data(), Eigen::Index(n1)).cast<float>();
    zF_ = Eigen::Map<const Eigen::VectorXd>(z.data(), Eigen::Index(n2)).cast<float>();
    const double sigma = leadingPair<float>(mf, yF_, zF_, tolerance, floor, tmp1F_, tmp2F_);
    Eigen::Map<Eigen::VectorXd>(y.data(), Eigen::Index(n1)) = yF_.cast<double>();
    Eigen::Map<Eigen::VectorXd>(z.data(), Eigen::Index(n2)) = zF_.cast<double>();
    return sigma;
  }

private:
  // Alternating power updates of the leading singular pair (y, z) of mp from z; returns sigma.
  template <class Scalar>
  static double leadingPair(const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>& mp,
                            Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> yv,
                            Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> zv, double tolerance, double floor,
                            Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& tmp1, Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& tmp2) {
    double sigma = 0, previous = 0;
    for (size_t it = 0; it < kMatrixMaxIterations; ++it) {
      tmp1.noalias() = mp * zv;
      const double ny = tmp1.norm();
      if (!(ny > floor)) return 0;
      yv = tmp1 / Scalar(ny);
      tmp2.noalias() = mp.transpose() * yv;
      sigma = tmp2.norm();
      if (!(sigma > floor)) return 0;
      zv = tmp2 / Scalar(sigma);
      if (std::abs(sigma - previous) <= tolerance * sigma) break;
      previous = sigma;
    }
    return sigma;
  }

  RowMatrix mp_;
  Eigen::MatrixXd weighted_;
  Eigen::VectorXd tmp1_, tmp2_;
  Eigen::VectorXf yF_, zF_, tmp1F_, tmp2F_;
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
  // An explicit float residual of order >= 3 (expandExplicit; e has no terms): each outer iteration is
  // then one fused pass (contractBoth), and the previous term's deflation rides on the next term's first.
  Tensor* residual = nullptr;

  TermSearch(const Tensor& tensor, const Expansion& expansion, const PowerOptions& o, PowerStats& s)
      : a(tensor), e(expansion), options(o), stats(s), x(tensor.order()) {
    for (size_t m = 0; m < a.order(); ++m) x[m].resize(a.dims[m]);
  }

  // Deflates the residual by alpha u (x) tail on the next pass over it (tail: the outer product of the
  // other modes' vectors, alpha included).
  void deflateLater(const std::vector<double>& u, const std::vector<double>& tail) {
    pendingU_ = Eigen::Map<const Eigen::VectorXd>(u.data(), Eigen::Index(u.size())).cast<float>();
    pendingTail_ = Eigen::Map<const Eigen::VectorXd>(tail.data(), Eigen::Index(tail.size())).cast<float>();
    pending_ = true;
  }

  // One pass over the residual's rows (mode 0 against the rest) that sets x[0] to the normalised
  // contraction u = R x_1 x[1] ... and m to R x_0 u: row i's second use (m += u_i row_i) finds it in L1,
  // so an outer iteration reads the residual once where contractAllBut and contractFirstMode read it
  // twice. Applies a pending deflation to each row first. Returns ||u||, or 0 when it is round-off.
  double contractBoth(Tensor& m, double floor) {
    const size_t n0 = a.dims[0], rest = a.size() / n0;
    kron_.resize(rest);
    kron_[0] = 1.0;
    size_t len = 1;
    for (size_t k = 1; k < a.order(); ++k) len = outerProductInPlace(kron_.data(), len, x[k]);
    kronF_ = Eigen::Map<const Eigen::VectorXd>(kron_.data(), Eigen::Index(rest)).cast<float>();
    accF_.resize(Eigen::Index(rest));
    uF_.resize(Eigen::Index(n0));
    contractRowsBoth(residual->single.data(), n0, rest, kronF_.data(), uF_.data(), accF_.data(),
                     pending_ ? pendingU_.data() : nullptr, pending_ ? pendingTail_.data() : nullptr);
    pending_ = false;
    const double n = double(uF_.cast<double>().norm());
    if (!(n > floor)) return 0;
    for (size_t i = 0; i < n0; ++i) x[0][i] = double(uF_(Eigen::Index(i))) / n;
    accF_ *= float(1.0 / n); // M, which the 3D inner solve reads in float; order 4 and up want a tensor
    if (a.order() > 3) {
      m.dims.assign(a.dims.begin() + 1, a.dims.end());
      m.data.resize(rest);
      Eigen::Map<Eigen::VectorXd>(m.data.data(), Eigen::Index(rest)) = accF_.cast<double>();
    }
    return n;
  }

  // The inner problem given u: the other modes of M = R x_0 u, into x[1..]. Returns M's leading
  // singular value sigma = u . R (x) x[1..], which is this term's alpha for (u, x[1..]) already; 0 when a
  // contraction is round-off.
  double solveInner(Tensor& m, Expansion& inner, std::vector<std::vector<double>>& y, double floor) {
    const size_t d = a.order();
    for (size_t k = 1; k < d; ++k) y[k - 1] = x[k];
    double sigma = 0;
    const double tolerance = options.tolerance * kInnerToleranceFactor;
    if (d == 3 && residual) {
      sigma = matrixPower.runSingle(accF_.data(), a.dims[1], a.dims[2], y[0], y[1], tolerance, floor);
    } else if (d == 3) {
      sigma = matrixPower.run(m, inner, y[0], y[1], tolerance, floor);
    } else {
      Hopm solve(m, inner);
      solve.refreshDots(y);
      size_t innerIterations = 0;
      bool innerConverged = false;
      sigma = solve.run(y, 0, kInnerMaxIterations, tolerance, floor, innerIterations, innerConverged)
                  .value_or(0.0);
    }
    if (sigma == 0) return 0;
    for (size_t k = 1; k < d; ++k) x[k] = y[k - 1];
    return sigma;
  }

  // The fused form of run's alternation, on the explicit residual: the same iterations, one pass each.
  // alpha never falls: a_{k-1} <= sigma_k <= a_k (sigma_k is the inner solve's, a_k the next pass's). So
  // where sigma_k already settles against a_{k-1}, the term stops before the pass, with u unchanged.
  std::optional<double> runFused(double floor, bool& converged) {
    Tensor m;
    Expansion inner(std::vector<size_t>(a.dims.begin() + 1, a.dims.end()));
    std::vector<std::vector<double>> y(x.begin() + 1, x.end());
    Eigen::Map<Eigen::VectorXd> u(x[0].data(), Eigen::Index(x[0].size()));
    double alpha = contractBoth(m, floor), previous = 0;
    converged = false;
    for (size_t it = 0; it < options.maxIterations && alpha > 0; ++it) {
      ++stats.iterations;
      const double sigma = solveInner(m, inner, y, floor);
      if (sigma == 0) return std::nullopt;
      if (std::abs(sigma - previous) <= kSigmaTolerance * options.tolerance * sigma) {
        converged = true;
        alpha = sigma;
        break;
      }
      alpha = contractBoth(m, floor);
      if (std::abs(alpha - previous) <= options.tolerance * alpha) {
        converged = true;
        break;
      }
      previous = alpha;
      // Momentum: u moves on past u_k along u_k - u_{k-1}. M = R x_0 u is linear in u, so the
      // extrapolated M is the same combination of the two passes' M: no extra pass.
      if (it > 0) {
        extrapolatedU_ = (1 + kMomentum) * u - kMomentum * previousU_;
        const double n = extrapolatedU_.norm();
        previousU_ = u;
        u = extrapolatedU_ / n;
        extrapolatedM_ = (float(1 + kMomentum) * accF_ - float(kMomentum) * previousM_) * float(1.0 / n);
        previousM_ = accF_;
        accF_ = extrapolatedM_;
      } else {
        previousU_ = u;
        previousM_ = accF_;
      }
    }
    if (!(alpha > 0)) return std::nullopt;
    return alpha;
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
      if (residual) {
        alpha = runFused(floor, converged);
      } else if (d <= 2) {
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
          if (solveInner(m, inner, y, floor) == 0) {
            alpha = 0.0;
            break;
          }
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

private:
  bool pending_ = false;
  Eigen::VectorXf pendingU_, pendingTail_, kronF_, accF_, uF_, previousM_, extrapolatedM_;
  Eigen::VectorXd previousU_, extrapolatedU_;
  std::vector<double> kron_;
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
  // The residual is searched at a power-of-two scale near 1 / (the data's RMS): the fused pass's
  // products of two residual-sized numbers then stay within float's range for HDR data of 1e-30 or 1e30
  // (a power of two changes no rounding, so 8-bit data gives the same bits).
  const double scale = unitRmsScale(aSquared, a.size());
  for (float& v : r.single) v *= float(scale);
  const Expansion none(a.dims); // deflation is in r
  TermSearch search(r, none, options, stats);
  search.residual = &r;
  const size_t rest = a.size() / a.dims[0];
  std::vector<double> kron(rest); // alpha times the outer product of modes 1..d-1, at r's scale
  while (e.terms() < maxTerms && residual > targetSquared && residual > kRoundoffEnergy * aSquared) {
    const std::optional<double> scaled = search.run(std::sqrt(std::max(residual, 0.0)) * scale, e.terms());
    if (!scaled) break;
    const double alpha = *scaled / scale;
    if (alpha * alpha <= kNegligibleTerm * aSquared) break;
    e.append(alpha, search.x);
    residual -= alpha * alpha;
    kron[0] = *scaled;
    size_t len = 1;
    for (size_t m = 1; m < a.order(); ++m) len = outerProductInPlace(kron.data(), len, search.x[m]);
    search.deflateLater(search.x[0], kron); // on the next term's first pass (none after the last term)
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
