#pragma once
// Colour spaces a model's three colour channels may be stored in. Lum/chroma is the
// orthonormal turn of RGB into Y = (R+G+B)/sqrt3, C1 = (R-G)/sqrt2, C2 = (R+G-2B)/sqrt6: luminance
// carries most of a texture's structure and the chroma channels need fewer terms, and because the turn is
// orthonormal the RGB error is exactly the sum of the three channels' errors, so the per-channel rule
// bounds the same total. Decoding turns back with the transpose (the engine does so in its shaders).
#include <cstddef>
#include <cstdint>
#include <span>

#include "format/grid.h"

namespace btfx::compress {

using format::ColourSpace; // what a model says its channels hold

// Rows: Y, C1, C2 in terms of R, G, B. Orthonormal: its inverse is its transpose.
extern const double kLumChroma[3][3];

// In place on three channel blocks of n samples each ([channel][sample]): RGB to Y C1 C2.
void rgbToLumChroma(std::span<float> values, size_t n);
// In place on three channel blocks of n samples each: Y C1 C2 back to RGB.
void lumChromaToRgb(std::span<double> values, size_t n);

} // namespace btfx::compress
