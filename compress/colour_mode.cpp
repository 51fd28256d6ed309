#include "compress/colour_mode.h"

#include "compress/factored_dc.h"

namespace btfx::compress {

using format::kColourModeChannels;

Tensor packColour(const format::Grid& g, std::span<const float> values, size_t channels) {
  const size_t textures = g.textures(), n = textures * g.texels;
  Tensor a({g.texels, g.views(), g.lights(), channels});
  for (size_t c = 0; c < channels; ++c)
    for (size_t i = 0; i < g.texels; ++i)
      for (size_t t = 0; t < textures; ++t) a.data[(i * textures + t) * channels + c] = double(values[c * n + t * g.texels + i]);
  return a;
}

std::vector<format::ModelChannel> compressColourPolygon(const format::PolygonTextures& p, const ChannelOptions& options,
                                                        const std::string& where) {
  const format::Grid& g = p.grid;
  if (p.channels != kColourModeChannels)
    throw Failure(inputError(where, "channels", "colour as a mode needs 3 colour channels, the polygon has " +
                                                    std::to_string(p.channels)));
  const size_t textures = g.textures();
  for (size_t c = 0; c < kColourModeChannels; ++c) checkFiniteSamples(p.channel(c), (where + " channel " + std::to_string(c)).c_str());
  Tensor a = packColour(g, p.values);
  // Each channel's share of the rule, as compressChannel would give it alone; the tensor meets their sum.
  double channelData[kColourModeChannels] = {};
  for (size_t i = 0; i < a.size(); ++i) channelData[i % kColourModeChannels] += a.data[i] * a.data[i];
  double channelTarget[kColourModeChannels] = {}, target = 0;
  for (size_t c = 0; c < kColourModeChannels; ++c) target += channelTarget[c] = options.rule.targetSquared(channelData[c], textures);

  std::vector<format::ModelChannel> out(kColourModeChannels);
  if (options.separateDc) {
    const std::vector<double> means = textureMeans(a); // [t * 3 + c]
    std::vector<double> stored(means.size());
    for (size_t c = 0; c < kColourModeChannels; ++c) {
      std::vector<double> dc(textures);
      for (size_t t = 0; t < textures; ++t) dc[t] = means[t * kColourModeChannels + c];
      out[c].dc = options.factorDc ? factorDc(dc, g.views(), g.lights(), g.texels, options.dcShare * channelTarget[c]) : quantizeDc(dc);
      const std::vector<double> q = dequantizeDc(out[c].dc);
      for (size_t t = 0; t < textures; ++t) stored[t * kColourModeChannels + c] = q[t];
    }
    subtractDc(a, stored); // the DC's rounding stays in the AC part, which is checked
  }
  ChannelOptions o = options;
  o.method = Method::Tpe3; // the power method on the 4-mode tensor
  o.separateDc = false;
  ChannelResult r = compressPackedTo(std::move(a), target, o);
  for (format::ModelChannel& e : out) {
    e.method = Method::Colour;
    e.terms.dims = r.dims;
    e.terms.q.resize(r.dims.size());
    e.terms.scales.resize(r.dims.size());
  }
  out[0].terms = std::move(r.terms);
  out[0].powerIterations = uint32_t(r.stats.powerIterations);
  out[0].nonConverged = uint32_t(r.stats.nonConverged);
  out[0].residualSquared = r.stats.residualSquared;
  out[0].targetSquared = r.stats.targetSquared;
  return out;
}

std::vector<std::vector<double>> decodeColourPolygon(const format::Grid& g, std::span<const format::ModelChannel> entries) {
  const format::QuantizedExpansion& terms = entries[0].terms;
  Tensor t(terms.dims);
  accumulate(dequantize(terms), terms.terms(), 1.0, t);
  const size_t textures = g.textures();
  std::vector<std::vector<double>> out(kColourModeChannels, std::vector<double>(textures * g.texels));
  for (size_t c = 0; c < kColourModeChannels; ++c) {
    const std::vector<double> dc = entries[c].dc.q.empty() ? std::vector<double>(textures, 0.0) : dequantizeDc(entries[c].dc);
    for (size_t tex = 0; tex < textures; ++tex)
      for (size_t i = 0; i < g.texels; ++i)
        out[c][tex * g.texels + i] = t.data[(i * textures + tex) * kColourModeChannels + c] + dc[tex];
  }
  return out;
}

} // namespace btfx::compress
