#pragma once
// Beyond the paper: missing textures as missing entries. The paper enters them as 0,
// so the expansion spends terms reproducing blank textures (about 2x the terms on the Table 2 data).
// Here they get weight 0: the rule counts only captured textures, and the fit is the weighted
// low-rank fit, solved by EM imputation: fill the missing textures, fit, refill them with the fit's
// decode, fit again. Each round's fit meets the rule on the filled tensor, which bounds the error on the
// captured entries, so the result always meets the rule there; the rounds make the filled entries
// consistent with a low-rank model, so each fit needs fewer terms.
#include <cstdint>
#include <span>
#include <vector>

#include "compress/channel_compressor.h"

namespace btfx::compress {

// The first fill: a missing texture takes, texel by texel, the mean of the captured textures of the
// same view; with none, of the same light; with none, of all captured textures; with none, 0.
std::vector<float> imputeMissing(const Grid& grid, std::span<const float> values, std::span<const uint8_t> present);

// ||values - decoded||^2 over the captured textures only.
double presentResidualSquared(const Grid& grid, std::span<const float> values, std::span<const double> decoded,
                              std::span<const uint8_t> present);

// compressChannel's MissingMode::Weighted path; stats.targetSquared is the rule for the captured
// textures, stats.residualSquared is measured on them, stats.dataSquared is theirs; the iteration counts
// and phase times sum over all rounds.
ChannelResult compressWeighted(const Grid& grid, std::span<const float> values, std::span<const uint8_t> present,
                               const ChannelOptions& options);

} // namespace btfx::compress
