#pragma once
// A colour-mode polygon (Method::Colour, beyond the paper: its three colour channels as one texel x view x
// light x colour tensor) in the form every other method has, one tpe3 tensor per channel. Term k of
// channel c is term k of the colour tensor with its colour vector's value at c folded into its
// coefficient, so the three channels share the texel, view and light vectors: the engine points the
// three channels' tensors at one factor array and gives each its own coefficients and DC.
//
// In a model the polygon's entries are all Method::Colour: the first (channel 0) holds the terms, with
// the colour mode last, and channel 0's DC; the others hold no terms, only their DC (FORMATS.md).
#include <cstddef>
#include <vector>

#include "format/model_format.h"

namespace btfx::format {

// Whether the polygon's colour channels are one colour-mode tensor.
inline bool colourMode(const Model& model, size_t polygon) {
  return model.channels == kColourModeChannels && model.tensors[polygon * model.channels].method == Method::Colour;
}

// Channel c's coefficients: alpha_k times the colour vector's value at c (its scale times its code / 32767),
// in double, rounded once to float. `colour` is a polygon's first, term-holding, colour-mode entry.
std::vector<float> colourChannelAlphas(const ModelChannel& colour, size_t channel);

} // namespace btfx::format
