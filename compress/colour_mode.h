#pragma once
// Beyond the paper: colour as a fourth mode (Method::Colour). A polygon's three colour channels packed as one
// texel x view x light x colour tensor, each channel's texture means separated as that channel's DC,
// and the rest expanded into rank-1 terms by the power method under the rule summed over the three
// channels: where the colours vary together (a highlight, a shadow) one term serves all three, where the
// per-channel methods pay for it three times. The model holds it as three entries (format/colour_terms.h);
// the engine decodes it as three tpe3 tensors that share their factors.
#include <span>
#include <string>
#include <vector>

#include "compress/channel_compressor.h"
#include "format/model_format.h"
#include "format/polygon_textures.h"

namespace btfx::compress {

// (texel, view, light, colour) packing of a polygon's first `channels` channels (values[(c * T + t) * Nt + x]):
// element (x * T + t) * channels + c. Method::Colour's packing with the model's 3.
Tensor packColour(const format::Grid& g, std::span<const float> values, size_t channels = format::kColourModeChannels);

// The polygon's three colour entries (channel 0 holds the terms). The options' DC, factored-DC, bits,
// projection, search and refinement settings apply as to one channel; their method is ignored. Needs
// three channels; missing textures enter as zeros (the paper's treatment: MissingMode::Dc). Entry 0
// records the residual and target of the whole tensor, the others 0.
std::vector<format::ModelChannel> compressColourPolygon(const format::PolygonTextures& p, const ChannelOptions& options,
                                                        const std::string& where);

// The three channels a colour-mode polygon's entries decode to, texture-major: [channel][texture * Nt + texel],
// the terms summed in double as the compressor's check sums them.
std::vector<std::vector<double>> decodeColourPolygon(const format::Grid& g, std::span<const format::ModelChannel> entries);

} // namespace btfx::compress
