#include "format/colour_terms.h"

namespace btfx::format {

std::vector<float> colourChannelAlphas(const ModelChannel& colour, size_t channel) {
  const QuantizedExpansion& e = colour.terms;
  std::vector<float> out(e.terms());
  const size_t mode = e.q.size() - 1; // the colour mode is last
  for (size_t k = 0; k < out.size(); ++k)
    out[k] = float(double(e.alpha[k]) * double(e.scales[mode][k]) * double(e.q[mode][k * kColourModeChannels + channel]) / kQuantMax);
  return out;
}

} // namespace btfx::format
