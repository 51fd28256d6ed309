#pragma once
// Tensor product expansion by the power method with deflation (Murakami et al., paper section 4),
// for tensors of any order. Each term is found by alternating power updates (each mode's vector is the
// normalised contraction of the residual with the other modes' vectors, updated one mode after
// another so every step raises alpha), then deflated. A search in double never materialises the
// residual: a contraction of R = A - sum_r alpha_r x_r is the contraction of A minus the earlier terms'
// contributions, which need only inner products of short vectors. A float search of order >= 3 (the
// tensor has its float copy, Tensor::single) keeps an explicit float residual instead: its contractions
// then cost the same for the 50th term as for the first. There each outer iteration is one pass over the
// residual that gives both contractions (compress/fused_contraction.h), a term's deflation rides on the
// next term's first pass, the inner 3D solve runs in float, u carries momentum between iterations, and
// a term may stop before its last pass (see runFused).
#include <cstddef>
#include <cstdint>

#include "compress/expansion.h"
#include "compress/tensor.h"

namespace btfx::compress {

enum class PowerStart {
  Random,   // seeded pseudo-random unit vectors (default: never orthogonal to the dominant component)
  Constant, // all-equal unit vectors; for tests of the degenerate start
};

struct PowerOptions {
  size_t maxIterations = 100; // per term; one iteration updates every mode once
  // Converged when alpha changes by at most this fraction between outer iterations; 1e-3 gives the
  // same term counts as 1e-4 (+0.2%) on the Table 2 data with a third fewer iterations (measured);
  // the stopping rule never depends on it (it is checked on the residual).
  double tolerance = 1e-3;
  uint64_t seed = 0x6274667863ULL; // start vectors derive from (seed, term, restart, mode) only
  PowerStart start = PowerStart::Random;
};

struct PowerStats {
  size_t iterations = 0;   // power iterations summed over terms
  size_t nonConverged = 0; // terms that hit maxIterations before the tolerance
  size_t restarts = 0;     // start vectors replaced because their contraction was round-off
};

// Appends terms to `e` (dims must equal a.dims; existing terms count as already deflated) until the
// running residual energy ||a||^2 - sum alpha^2 is at most targetSquared, or e has maxTerms terms, or
// the residual is exhausted (round-off), then orders all terms by decreasing alpha. Returns the running
// residual energy, clamped at 0.
// Preconditions: finite data (callers check); a.order() >= 1.
double expandPowerMethod(const Tensor& a, double targetSquared, size_t maxTerms, const PowerOptions& options,
                         Expansion& e, PowerStats& stats);

} // namespace btfx::compress
