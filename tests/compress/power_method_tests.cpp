#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "compress/power_method.h"
#include "compress/svd_baseline.h"
#include "compress/symmetric_eigen.h"
#include "test_tensors.h"

using namespace btfx::compress;

namespace {

double relativeError(const Tensor& a, const Expansion& e) {
  return std::sqrt(residualSquared(a, e, e.terms()) / squaredNorm(a.data));
}

Expansion expand(const Tensor& a, double relativeTarget, size_t maxTerms, PowerStats& stats,
                 PowerOptions options = {}) {
  Expansion e(a.dims);
  expandPowerMethod(a, relativeTarget * relativeTarget * squaredNorm(a.data), maxTerms, options, e, stats);
  return e;
}

bool allFinite(const Expansion& e) {
  for (double a : e.alpha)
    if (!std::isfinite(a)) return false;
  for (const auto& f : e.factors)
    for (double v : f)
      if (!std::isfinite(v)) return false;
  return true;
}

} // namespace

TEST_CASE("an all-zero tensor expands to zero terms") {
  Tensor a({6, 4, 5});
  PowerStats stats;
  Expansion e(a.dims);
  CHECK(expandPowerMethod(a, 0.0, 10, {}, e, stats) == 0.0);
  CHECK(e.terms() == 0);
}

TEST_CASE("exact rank-r tensors with orthogonal factors are recovered in r terms") {
  for (size_t order : {3u, 4u}) {
    CAPTURE(order);
    const std::vector<size_t> dims = order == 3 ? std::vector<size_t>{12, 9, 10} : std::vector<size_t>{8, 6, 5, 7};
    const Expansion truth = test::lowRank(dims, {10.0, 6.0, 3.0, 1.5}, true, 3 + order);
    const Tensor a = test::toTensor(truth);
    PowerStats stats;
    const Expansion e = expand(a, 1e-6, 20, stats, PowerOptions{.maxIterations = 500, .tolerance = 1e-12});
    CHECK(e.terms() == 4);
    CHECK(relativeError(a, e) < 1e-4);
    for (size_t r = 0; r < 4; ++r) CHECK(e.alpha[r] == doctest::Approx(truth.alpha[r]).epsilon(1e-6));
  }
}

TEST_CASE("non-orthogonal rank-3 factors need more greedy terms than the rank") {
  const Expansion truth = test::lowRank({10, 8, 9}, {5.0, 4.0, 3.0}, false, 21);
  const Tensor a = test::toTensor(truth);
  PowerStats stats;
  const Expansion e = expand(a, 1e-4, 60, stats, PowerOptions{.maxIterations = 500, .tolerance = 1e-10});
  MESSAGE("greedy deflation needed " << e.terms() << " terms for a rank-3 tensor with random factors");
  CHECK(relativeError(a, e) < 1e-4);
  CHECK(e.terms() > 3);
}

TEST_CASE("two equal leading components are both found") {
  const Expansion truth = test::lowRank({9, 7, 8}, {2.0, 2.0}, true, 5);
  const Tensor a = test::toTensor(truth);
  PowerStats stats;
  const Expansion e = expand(a, 1e-6, 10, stats, PowerOptions{.maxIterations = 1000, .tolerance = 1e-13});
  CHECK(e.terms() == 2);
  CHECK(relativeError(a, e) < 1e-4);
  CHECK(allFinite(e));
}

TEST_CASE("a start vector orthogonal to everything left is restarted, not normalised round-off") {
  // Every light-mode fibre sums to zero (like texel fibres after DC separation), so constant start
  // vectors contract to round-off.
  uint64_t s = 9;
  Tensor a({6, 5, 4});
  for (double& v : a.data) v = test::pseudoRandom(s);
  for (size_t f = 0; f < 30; ++f) {
    double mean = 0;
    for (size_t k = 0; k < 4; ++k) mean += a.data[f * 4 + k] / 4;
    for (size_t k = 0; k < 4; ++k) a.data[f * 4 + k] -= mean;
  }
  PowerStats stats;
  const Expansion e = expand(a, 1e-3, 200, stats, PowerOptions{.start = PowerStart::Constant});
  CHECK(stats.restarts >= 1);
  CHECK(allFinite(e));
  CHECK(relativeError(a, e) < 1e-3);
}

TEST_CASE("magnitudes of 1e-30 and 1e30 give the same expansion up to scale") {
  const Expansion truth = test::lowRank({8, 6, 7}, {3.0, 2.0, 1.0}, true, 13);
  const Tensor base = test::toTensor(truth);
  for (double scale : {1e-30, 1e30}) {
    CAPTURE(scale);
    Tensor a = base;
    for (double& v : a.data) v *= scale;
    PowerStats stats;
    const Expansion e = expand(a, 1e-6, 10, stats, PowerOptions{.maxIterations = 500, .tolerance = 1e-12});
    CHECK(e.terms() == 3);
    CHECK(allFinite(e));
    CHECK(e.alpha[0] / scale == doctest::Approx(3.0).epsilon(1e-6));
    CHECK(relativeError(a, e) < 1e-4);
  }
}

TEST_CASE("tensors with a mode of size 1 expand like the matrix they are") {
  for (size_t one : {0u, 1u, 2u}) {
    CAPTURE(one);
    std::vector<size_t> dims = {5, 6, 4};
    dims[one] = 1;
    uint64_t s = 17 + one;
    Tensor a(dims);
    for (double& v : a.data) v = test::pseudoRandom(s);
    PowerStats stats;
    const Expansion e = expand(a, 1e-8, 40, stats, PowerOptions{.maxIterations = 500, .tolerance = 1e-12});
    CHECK(allFinite(e));
    CHECK(relativeError(a, e) < 1e-6);
    CHECK(e.terms() <= 5); // a 1 x m x n tensor is an m x n matrix of rank <= min(m, n)
  }
}

TEST_CASE("the iteration cap is honoured and non-converged terms are counted") {
  uint64_t s = 23;
  Tensor a({10, 9, 8});
  for (double& v : a.data) v = test::pseudoRandom(s);
  PowerStats stats;
  const Expansion e = expand(a, 0.5, 50, stats, PowerOptions{.maxIterations = 1, .tolerance = 1e-15});
  CHECK(e.terms() > 0);
  CHECK(stats.nonConverged == e.terms());
  CHECK(stats.iterations == e.terms());
}

TEST_CASE("the running residual is the measured one, and results repeat exactly") {
  uint64_t s = 31;
  Tensor a({12, 7, 9});
  for (double& v : a.data) v = test::pseudoRandom(s);
  PowerStats stats;
  Expansion e(a.dims);
  const double running = expandPowerMethod(a, 0.3 * squaredNorm(a.data), 100, {}, e, stats);
  CHECK(running == doctest::Approx(residualSquared(a, e, e.terms())).epsilon(1e-6));
  Expansion again(a.dims);
  PowerStats stats2;
  expandPowerMethod(a, 0.3 * squaredNorm(a.data), 100, {}, again, stats2);
  CHECK(again.alpha == e.alpha);
  CHECK(again.factors == e.factors);
}

TEST_CASE("the greedy error after K terms is never below the best rank-K error of any unfolding") {
  uint64_t s = 41;
  Tensor a({10, 6, 8});
  for (double& v : a.data) v = test::pseudoRandom(s);
  for (size_t i = 0; i < a.size(); ++i) a.data[i] += 0.5 * std::sin(double(i) * 0.01);
  PowerStats stats;
  Expansion e(a.dims);
  expandPowerMethod(a, 0.0, 8, {}, e, stats);
  // Singular values of each mode unfolding.
  for (size_t mode = 0; mode < 3; ++mode) {
    const size_t n = a.dims[mode], rest = a.size() / n;
    Eigen::MatrixXd m(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(rest));
    size_t idx = 0;
    for (size_t i = 0; i < 10; ++i)
      for (size_t j = 0; j < 6; ++j)
        for (size_t k = 0; k < 8; ++k, ++idx) {
          const size_t ix[3] = {i, j, k};
          size_t c = 0;
          for (size_t q = 0; q < 3; ++q)
            if (q != mode) c = c * a.dims[q] + ix[q];
          m(Eigen::Index(ix[mode]), Eigen::Index(c)) = a.data[idx];
        }
    // The squared singular values of the unfolding: the eigenvalues of its (n x n) Gram matrix.
    const Eigen::VectorXd s2 = symmetricEigen(m * m.transpose()).values;
    for (size_t k = 1; k <= e.terms(); ++k) {
      double tail = 0;
      for (Eigen::Index q = Eigen::Index(k); q < s2.size(); ++q) tail += std::max(s2(q), 0.0);
      CAPTURE(mode);
      CAPTURE(k);
      CHECK(residualSquared(a, e, k) >= tail * (1 - 1e-9));
    }
  }
}

TEST_CASE("float search passes agree with double accumulation within 1e-5 relative") {
  // Stated bound: each float pass sums over one mode of at most 12 values here; the relative error of
  // alpha is then about 1e-7 * sqrt(12), far inside 1e-5.
  const Expansion truth = test::lowRank({12, 9, 10}, {10.0, 6.0, 3.0, 1.5}, true, 3);
  Tensor a = test::toTensor(truth);
  PowerStats sd, sf;
  const PowerOptions options{.maxIterations = 500, .tolerance = 1e-10};
  const Expansion ed = expand(a, 1e-3, 20, sd, options);
  a.makeSingle();
  const Expansion ef = expand(a, 1e-3, 20, sf, options);
  REQUIRE(ed.terms() == ef.terms());
  for (size_t r = 0; r < ed.terms(); ++r) CHECK(ef.alpha[r] == doctest::Approx(ed.alpha[r]).epsilon(1e-5));
  a.single.clear();
  CHECK(relativeError(a, ef) < 2e-3);
}

TEST_CASE("a float search continued from earlier terms deflates them and matches the double search") {
  // The float search keeps an explicit residual: continuing an expansion must start it from A minus the
  // terms handed in, so the continued expansion meets the tighter target with the double search's terms.
  uint64_t s = 53;
  Tensor a({14, 9, 11});
  for (double& v : a.data) v = test::pseudoRandom(s);
  for (size_t i = 0; i < a.size(); ++i) a.data[i] += 2.0 * std::sin(double(i % 14) * 0.4) * std::cos(double(i / 14) * 0.05);
  const PowerOptions options{.maxIterations = 500, .tolerance = 1e-10};
  PowerStats sd, sf;
  Expansion ed = expand(a, 0.5, 100, sd, options);
  const double loose = double(ed.terms());
  expandPowerMethod(a, 0.3 * 0.3 * squaredNorm(a.data), 100, options, ed, sd);
  Tensor single = a;
  single.makeSingle();
  Expansion ef = expand(single, 0.5, 100, sf, options);
  CHECK(double(ef.terms()) == loose);
  const double running = expandPowerMethod(single, 0.3 * 0.3 * squaredNorm(a.data), 100, options, ef, sf);
  CHECK(ef.terms() > loose);
  CHECK(ef.terms() == ed.terms());
  CHECK(relativeError(a, ef) <= 0.3 * (1 + 1e-4));
  CHECK(running == doctest::Approx(residualSquared(a, ef, ef.terms())).epsilon(1e-4));
  for (size_t r = 0; r < ed.terms(); ++r) CHECK(ef.alpha[r] == doctest::Approx(ed.alpha[r]).epsilon(1e-4));
}
