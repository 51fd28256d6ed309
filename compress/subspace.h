#pragma once
// Projection of a tensor onto leading subspaces of its modes (sequentially truncated higher-order SVD),
// the speed-up of the expansion: the power method then runs on the small core, and its vectors map
// back through the bases. Because the core's expansion lies inside the subspace and A - P(A) is
// orthogonal to it, the error splits exactly:
//   ||A - X||^2 = ||A - P(A)||^2 + ||core - X_core||^2,
// so a stopping rule is met on A when the core's residual is below target - truncation.
#include <cstddef>
#include <vector>

#include "compress/expansion.h"
#include "compress/tensor.h"

namespace btfx::compress {

struct SubspaceProjection {
  Tensor core;                            // dims[m] = ranks[m]
  std::vector<std::vector<double>> bases; // bases[m]: dims[m] x ranks[m], row-major; empty = identity
  std::vector<size_t> fullDims;
  // ||A - P(A)||^2, measured as ||A||^2 - ||core||^2 with the core projected in float: to about 1e-7 of
  // ||A||^2, far below any rule's target (the rule itself is checked on the exact residual).
  double truncationSquared = 0;
};

// Projects `a`, discarding per mode at most budgetSquared / order of energy (smallest ranks that do),
// modes visited from the largest to the smallest. Modes whose rank would stay within `keepFraction` of
// their size are left unprojected (identity). Deterministic: eigenvector signs are fixed so the largest
// component is positive.
SubspaceProjection projectLeadingSubspaces(const Tensor& a, double budgetSquared, double keepFraction = 0.9);

// Maps an expansion of the core back to the full tensor's modes: x^m = B_m x_core^m (unit vectors stay
// unit vectors because the bases are orthonormal).
Expansion liftExpansion(const SubspaceProjection& p, const Expansion& core);

} // namespace btfx::compress
