#pragma once
// Packing one polygon's textures of one colour channel into the matrix or tensor a method expands
// (paper section 4), and the DC separation the paper applies before TPE.
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "compress/tensor.h"

namespace btfx::compress {

enum class Method : uint32_t {
  Svd = 0,  // texel x condition matrix B, size Nt x (Nvt Nvp Nlt Nlp)   (eigentexture)
  Tpe3 = 1, // texel x view x light tensor A, Nt x (Nvt Nvp) x (Nlt Nlp) (paper eq. 3)
  Tpe4 = 2, // texel x view x light-theta x light-phi tensor A2, Nt x (Nvt Nvp) x Nlt x Nlp
  Tucker = 3, // the 3D tensor by N-mode SVD (tucker.h): core and three bases, not rank-1 terms
};
constexpr Method kLastMethod = Method::Tucker;
std::string_view methodName(Method m);
// Parses "svd", "tpe3", "tpe4", "tucker"; false for anything else.
bool parseMethod(std::string_view name, Method& out);

// The sampling grid of a texture set: texture index = ((vt * Nvp + vp) * Nlt + lt) * Nlp + lp.
struct Grid {
  size_t texels = 0, viewTheta = 0, viewPhi = 0, lightTheta = 0, lightPhi = 0;
  size_t views() const { return viewTheta * viewPhi; }
  size_t lights() const { return lightTheta * lightPhi; }
  size_t textures() const { return views() * lights(); }
};

// Mode sizes of a method's packing.
std::vector<size_t> packedDims(Method m, const Grid& g);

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
