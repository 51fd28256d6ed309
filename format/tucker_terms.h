#pragma once
// A Tucker channel (compress/tucker.h) in the form every other method has, a texel basis times
// per-texture coefficients: the r0 texel basis vectors U0 as rank-1 terms, with coefficient
// c_k0(v, l) = sum G[k0][k1][k2] U1[v][k1] U2[l][k2] for every texture, re-quantised to 16 bits per
// vector (format/quantized.h). Readers that draw rank-1 terms (the engine's two render paths) then treat
// it as an SVD channel holding r0 x textures coefficients instead of the small core and bases.
#include "format/model_format.h"

namespace btfx::format {

// The channel as Method::Svd terms with the same DC; `channel` must be a Tucker channel.
ModelChannel svdFormOfTucker(const ModelChannel& channel);

} // namespace btfx::format
