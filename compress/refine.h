#pragma once
// Beyond the paper: after the greedy pass, all K terms refined jointly by alternating
// least squares (CP-ALS): each mode's K vectors in turn solve the linear least-squares problem with the
// other modes fixed. Greedy deflation needs more terms than a tensor's rank when factors are not
// orthogonal; refinement reaches the same error with fewer.
#include <cstddef>

#include "compress/expansion.h"
#include "compress/tensor.h"

namespace btfx::compress {

struct RefineOptions {
  size_t maxSweeps = 30;
  // Stop when a sweep lowers ||R||^2 by less than this fraction of ||A||^2.
  double tolerance = 1e-9;
};

// Refines e (dims = a.dims) in place; keeps unit vectors and alpha >= 0 (signs move into the vectors),
// terms in decreasing alpha. Returns ||a - e||^2 computed from the residual. Never increases the error
// beyond the input's: if a sweep would (ill-conditioned Gram), it is undone and refinement stops.
double refineAls(const Tensor& a, Expansion& e, const RefineOptions& options = {});

// The fewest leading terms of a greedy expansion that, refined, meet targetSquared on `a`: a binary
// search over the term count. e is replaced by the refined expansion of that many terms; if even all
// terms refined miss, e is refined whole. Returns its ||a - e||^2.
double refineToFewestTerms(const Tensor& a, Expansion& e, double targetSquared, const RefineOptions& options = {});

} // namespace btfx::compress
