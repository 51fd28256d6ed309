#pragma once
// Packing one polygon's textures of one colour channel into the matrix or tensor a method expands
// (paper section 4), and the DC separation the paper applies before TPE.
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "compress/tensor.h"
#include "format/grid.h"

namespace btfx::compress {

// The grid and the packings are the format's (format/grid.h); compression works in them.
using format::ColourSpace;
using format::Grid;
using format::kLastMethod;
using format::Method;
using format::methodName;
using format::packedDims;
using format::parseMethod;

// Packs texture-major samples (values[texture * texels + texel], what the raw database stores per
// channel) into the method's tensor. Every packing shares one element order (texel slowest, then the
// texture index), so this is one transpose; only dims differ.
Tensor pack(Method m, const Grid& g, std::span<const float> values);

// Each texture's mean over its texels (paper: "we subtract DC components from all the textures").
// `a` has texel mode first and the remaining modes flatten to the texture index.
std::vector<double> textureMeans(const Tensor& a);
// a[texel, texture] -= dc[texture].
void subtractDc(Tensor& a, std::span<const double> dc);

} // namespace btfx::compress
