#include <doctest/doctest.h>

#include "compress/expansion.h"
#include "compress/fused_contraction.h"
#include "compress/tensor.h"
#include "test_tensors.h"

using namespace btfx::compress;

TEST_CASE("contractAllBut matches a brute-force sum for every mode of a 4D tensor") {
  uint64_t s = 7;
  Tensor a({3, 4, 2, 5});
  for (double& v : a.data) v = test::pseudoRandom(s);
  std::vector<std::vector<double>> x;
  for (size_t d : a.dims) x.push_back(test::randomUnit(d, s));
  std::vector<const double*> ptrs;
  for (auto& v : x) ptrs.push_back(v.data());
  std::vector<double> scratch;
  for (size_t mode = 0; mode < 4; ++mode) {
    std::vector<double> out(a.dims[mode]), brute(a.dims[mode], 0.0);
    contractAllBut(a, ptrs, mode, out, scratch);
    size_t idx = 0;
    for (size_t i = 0; i < 3; ++i)
      for (size_t j = 0; j < 4; ++j)
        for (size_t k = 0; k < 2; ++k)
          for (size_t l = 0; l < 5; ++l, ++idx) {
            const size_t ix[4] = {i, j, k, l};
            double p = a.data[idx];
            for (size_t m = 0; m < 4; ++m)
              if (m != mode) p *= x[m][ix[m]];
            brute[ix[mode]] += p;
          }
    for (size_t i = 0; i < out.size(); ++i) CHECK(out[i] == doctest::Approx(brute[i]).epsilon(1e-12));
  }
}

TEST_CASE("accumulate builds the tensor of an expansion and residualSquared measures it") {
  const Expansion e = test::lowRank({4, 3, 5}, {3.0, 1.0}, true, 11);
  Tensor t = test::toTensor(e);
  CHECK(squaredNorm(t.data) == doctest::Approx(10.0)); // orthonormal factors: 3^2 + 1^2
  CHECK(residualSquared(t, e, 2) < 1e-24);
  CHECK(residualSquared(t, e, 1) == doctest::Approx(1.0));
}

TEST_CASE("squaredNorm keeps 1e-30 and 1e30 data in range and agrees with a float sum within its bound") {
  std::vector<double> tiny(1000, 1e-30), huge(1000, 1e30);
  CHECK(squaredNorm(tiny) == doctest::Approx(1000e-60));
  CHECK(squaredNorm(huge) == doctest::Approx(1000e60));
  // Float accumulation over n values errs by at most about n * 2^-24 relative; over 352,512 values
  // (a paper-sized tensor) that bound is 2.1%; the double sum is the reference.
  uint64_t s = 5;
  std::vector<double> v(352512);
  float f = 0;
  for (double& x : v) {
    x = std::round(128 + 127 * test::pseudoRandom(s));
    f += float(x * x);
  }
  const double d = squaredNorm(v);
  CHECK(std::abs(double(f) - d) / d < 352512 * 0x1.0p-24);
}

TEST_CASE("the fused pass gives both contractions and the deflation, for any row and column count") {
  // Rows not a multiple of the 4-row block, columns not a multiple of the 8 lanes: every tail runs.
  for (const auto& [rows, cols] : {std::pair<size_t, size_t>{7, 29}, {4, 8}, {1, 3}, {9, 1800}}) {
    uint64_t s = 3 + rows;
    std::vector<float> r(rows * cols), k(cols), p(rows), q(cols), u(rows), m(cols);
    for (float& v : r) v = float(test::pseudoRandom(s));
    for (float& v : k) v = float(test::pseudoRandom(s));
    for (float& v : p) v = float(test::pseudoRandom(s));
    for (float& v : q) v = float(test::pseudoRandom(s));
    std::vector<double> deflated(rows * cols);
    for (size_t i = 0; i < rows; ++i)
      for (size_t j = 0; j < cols; ++j) deflated[i * cols + j] = double(r[i * cols + j]) - double(p[i]) * double(q[j]);
    contractRowsBoth(r.data(), rows, cols, k.data(), u.data(), m.data(), p.data(), q.data());
    std::vector<double> mu(cols, 0.0);
    for (size_t i = 0; i < rows; ++i) {
      double ui = 0;
      for (size_t j = 0; j < cols; ++j) {
        CHECK(double(r[i * cols + j]) == doctest::Approx(deflated[i * cols + j]).epsilon(1e-6));
        ui += deflated[i * cols + j] * double(k[j]);
      }
      CHECK(double(u[i]) == doctest::Approx(ui).epsilon(1e-4).scale(1.0));
      for (size_t j = 0; j < cols; ++j) mu[j] += double(u[i]) * deflated[i * cols + j];
    }
    for (size_t j = 0; j < cols; ++j) CHECK(double(m[j]) == doctest::Approx(mu[j]).epsilon(1e-4).scale(1.0));
    // Without a deflation the rows stay as they are and the same contractions come out.
    const std::vector<float> before = r, uBefore = u;
    contractRowsBoth(r.data(), rows, cols, k.data(), u.data(), m.data(), nullptr, nullptr);
    CHECK(r == before);
    for (size_t i = 0; i < rows; ++i) CHECK(u[i] == doctest::Approx(uBefore[i]).epsilon(1e-6));
  }
}
