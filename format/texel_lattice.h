#pragma once
// The fixed triangular texel lattice every polygon gets (paper section 3, "fixed triangles"), shared by
// acquisition, the engine's fragment shaders (shaders/texel_lattice.h) and format/FORMATS.md: n texels
// per edge, Nt = n(n+1)/2; row r in [0, n), column c in [0, n - r); texel index r n - r (r - 1) / 2 + c at
// texture coordinates (s0, s1) = (c, r) / (n - 1), i.e. the point (1 - s0 - s1) v0 + s0 v1 + s1 v2.
#include <cstddef>
#include <vector>

namespace btfx::format {

struct TexelCoord {
  float s0 = 0, s1 = 0; // weights of corners 1 and 2; corner 0 gets 1 - s0 - s1
};

inline size_t texelCount(size_t perEdge) { return perEdge * (perEdge + 1) / 2; }
inline size_t texelIndex(size_t perEdge, size_t r, size_t c) { return r * perEdge - r * (r - 1) / 2 + c; }

// The lattice's edge length n for a texel count n(n+1)/2; 0 if `texels` is not a triangle number.
size_t triangleSide(size_t texels);

// The texture coordinates of every texel, by texel index (n = 1: the single texel at the centroid).
std::vector<TexelCoord> texelLattice(size_t perEdge);

} // namespace btfx::format
