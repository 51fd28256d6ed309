#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "engine/render/decode_pass.h"
#include "support/gpu_fixture.h"

using namespace btfx;

namespace {

// The decode computed in double on the CPU: the reference the compute shader is checked against.
std::vector<double> decodeOnCpu(const engine::DecodeProblem& p) {
  std::vector<double> out(size_t(p.conditions) * p.texels);
  for (uint32_t c = 0; c < p.conditions; ++c)
    for (uint32_t t = 0; t < p.texels; ++t) {
      double sum = p.dc[c];
      for (uint32_t k = 0; k < p.terms; ++k) sum += double(p.coefficients[c * p.terms + k]) * p.basis[k * p.texels + t];
      out[c * p.texels + t] = sum;
    }
  return out;
}

} // namespace

TEST_CASE("the compute decode matches a double-precision CPU decode") {
  test::GpuFixture gpu;
  engine::DecodePass pass(gpu.device());
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);

  struct Case {
    uint32_t texels, terms, conditions;
  };
  // 136 texels (the paper's lattice, not a multiple of the workgroup), one texel, zero terms (DC only).
  for (Case c : {Case{136, 24, 27}, Case{1, 3, 5}, Case{136, 0, 9}, Case{200, 96, 3}}) {
    CAPTURE(c.texels);
    CAPTURE(c.terms);
    std::vector<float> basis(size_t(c.texels) * c.terms), coefficients(size_t(c.conditions) * c.terms), dc(c.conditions);
    for (float& x : basis) x = uniform(rng);
    for (float& x : coefficients) x = 10.0f * uniform(rng);
    for (float& x : dc) x = 128.0f + 100.0f * uniform(rng);
    const engine::DecodeProblem problem{c.texels, c.terms, c.conditions, basis, coefficients, dc};
    const std::vector<float> gpuOut = pass.decode(problem);
    const std::vector<double> cpuOut = decodeOnCpu(problem);
    REQUIRE(gpuOut.size() == cpuOut.size());
    double worst = 0;
    for (size_t i = 0; i < cpuOut.size(); ++i) worst = std::max(worst, std::abs(cpuOut[i] - gpuOut[i]));
    // float32 sums of up to 96 products of size <= 10 around 128: a few ulp of 256 each.
    CHECK(worst < 1e-3);
  }
}

TEST_CASE("a decode with mismatched array sizes is refused") {
  test::GpuFixture gpu;
  engine::DecodePass pass(gpu.device());
  std::vector<float> basis(10), coefficients(3), dc(1);
  CHECK_THROWS_AS(pass.decode({5, 2, 1, basis, coefficients, dc}), Failure);
}
