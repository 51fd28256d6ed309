#pragma once
// The eigentexture baseline (paper section 4, Table 2 "SVD"): the texel x condition matrix
// B (Nt x textures) approximated by its leading singular triplets, computed through the Gram matrix
// of its smaller side (compress/symmetric_eigen.h).
#include <cstddef>

#include "compress/expansion.h"
#include "compress/tensor.h"

namespace btfx::compress {

struct SvdTruncation {
  Expansion expansion;        // order 2: factors[0] texel vectors, factors[1] condition vectors
  double residualSquared = 0; // sum of the discarded squared singular values
};

// The fewest leading singular triplets of `b` (an order-2 tensor) whose discarded energy is at most
// targetSquared, but no more than maxTerms; `extraTerms` more are kept when available (used when a
// quantised model misses the target by a hair). Signs are fixed so each texel vector's largest
// component is positive (deterministic output).
SvdTruncation truncatedSvd(const Tensor& b, double targetSquared, size_t maxTerms, size_t extraTerms = 0);

} // namespace btfx::compress
