#pragma once
// Beyond the paper: Tucker decomposition by the N-mode SVD, as TensorTextures
// (Vasilescu and Terzopoulos) do, as a stronger reference than the greedy expansion. The 3D tensor
// (texel, view, light) of paper eq. 3 becomes
//   A ~ G x_0 U0 x_1 U1 x_2 U2,  U_m orthonormal (dims[m] x ranks[m]), core G ranks[0] x ranks[1] x ranks[2],
// ranks by sequentially truncated HOSVD (subspace.h), then 16-bit storage: every basis vector with its
// own scale, the core with one scale per texel-basis slice G[k0, :, :]; the stopping rule is checked on
// the dequantised model, as for every method.
//
// For the engine it is a texel basis times per-condition coefficients, like the others: texel t of
// texture (v, l) is DC + sum_k0 U0[t][k0] c_k0(v, l), c_k0(v, l) = sum_{k1, k2} G[k0][k1][k2] U1[v][k1] U2[l][k2].
#include <cstdint>
#include <vector>

#include "compress/tensor.h"
#include "format/quantized.h"

namespace btfx::compress {

using format::QuantizedTucker;
using format::tuckerBytes;

struct TuckerStats {
  double residualSquared = 0; // ||a - decode||^2 after quantisation
  double truncationSquared = 0;
  size_t rounds = 0; // truncate-quantise-check rounds
};

// Compresses a 3-mode tensor (DC already separated) until ||a - decode||^2 <= targetSquared (or the
// ranks are full). Deterministic.
QuantizedTucker compressTucker(const Tensor& a, double targetSquared, TuckerStats& stats);

// The tensor the stored numbers decode to, in double (dims = t.dims).
Tensor decodeTucker(const QuantizedTucker& t);

} // namespace btfx::compress
