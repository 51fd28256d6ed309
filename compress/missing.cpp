#include "compress/missing.h"

#include <algorithm>

namespace btfx::compress {

std::vector<float> imputeMissing(const Grid& grid, std::span<const float> values, std::span<const uint8_t> present) {
  const size_t texels = grid.texels, views = grid.views(), lights = grid.lights();
  std::vector<float> out(values.begin(), values.end());
  // Sums of the captured textures per view, per light and over all, in one pass in texture order (the
  // order a per-texture mean would add them in, so the means are the same to the last bit).
  std::vector<double> viewSum(views * texels, 0.0), lightSum(lights * texels, 0.0), allSum(texels, 0.0);
  std::vector<size_t> viewCount(views, 0), lightCount(lights, 0);
  size_t allCount = 0;
  bool anyMissing = false;
  for (size_t t = 0; t < views * lights; ++t) {
    if (!present[t]) {
      anyMissing = true;
      continue;
    }
    const size_t view = t / lights, light = t % lights;
    ++viewCount[view], ++lightCount[light], ++allCount;
    const float* v = values.data() + t * texels;
    for (size_t i = 0; i < texels; ++i) {
      viewSum[view * texels + i] += v[i];
      lightSum[light * texels + i] += v[i];
      allSum[i] += v[i];
    }
  }
  if (!anyMissing) return out;
  for (size_t t = 0; t < views * lights; ++t) {
    if (present[t]) continue;
    const size_t view = t / lights, light = t % lights;
    const double* sum = allSum.data();
    size_t count = allCount;
    if (viewCount[view]) sum = viewSum.data() + view * texels, count = viewCount[view];
    else if (lightCount[light]) sum = lightSum.data() + light * texels, count = lightCount[light];
    for (size_t i = 0; i < texels; ++i) out[t * texels + i] = float(sum[i] / double(std::max<size_t>(count, 1)));
  }
  return out;
}

double presentResidualSquared(const Grid& grid, std::span<const float> values, std::span<const double> decoded,
                              std::span<const uint8_t> present) {
  double sum = 0;
  for (size_t t = 0; t < grid.textures(); ++t)
    if (present[t])
      for (size_t i = 0; i < grid.texels; ++i) {
        const double e = decoded[t * grid.texels + i] - double(values[t * grid.texels + i]);
        sum += e * e;
      }
  return sum;
}

ChannelResult compressWeighted(const Grid& grid, std::span<const float> values, std::span<const uint8_t> present,
                               const ChannelOptions& options) {
  size_t captured = 0;
  double data = 0;
  for (size_t t = 0; t < grid.textures(); ++t)
    if (present[t]) {
      ++captured;
      for (size_t i = 0; i < grid.texels; ++i) data += double(values[t * grid.texels + i]) * values[t * grid.texels + i];
    }
  const double target = options.rule.targetSquared(data, captured);
  std::vector<float> filled = imputeMissing(grid, values, present);
  ChannelStats total;
  ChannelResult r;
  const size_t rounds = std::max<size_t>(options.emRounds, 1);
  for (size_t round = 0; round < rounds; ++round) {
    r = compressPackedTo(pack(options.method, grid, filled), target, options);
    total.powerIterations += r.stats.powerIterations;
    total.nonConverged += r.stats.nonConverged;
    total.restarts += r.stats.restarts;
    total.verifyRounds += r.stats.verifyRounds;
    for (size_t p = 0; p < kPhaseCount; ++p) total.phaseSeconds[p] += r.stats.phaseSeconds[p];
    if (round + 1 == rounds) break;
    const std::vector<double> decoded = decodeChannel(grid, r);
    for (size_t t = 0; t < grid.textures(); ++t)
      if (!present[t])
        for (size_t i = 0; i < grid.texels; ++i) filled[t * grid.texels + i] = float(decoded[t * grid.texels + i]);
  }
  const std::vector<double> decoded = decodeChannel(grid, r);
  total.coreDims = r.stats.coreDims;
  total.truncationSquared = r.stats.truncationSquared;
  total.dataSquared = data;
  total.targetSquared = r.stats.targetSquared;
  total.residualSquared = presentResidualSquared(grid, values, decoded, present);
  total.metTarget = total.residualSquared <= total.targetSquared;
  r.stats = total;
  return r;
}

} // namespace btfx::compress
