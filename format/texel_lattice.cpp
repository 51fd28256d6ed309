#include "format/texel_lattice.h"

#include <cassert>

namespace btfx::format {

size_t triangleSide(size_t texels) {
  for (size_t n = 1; n * (n + 1) / 2 <= texels; ++n)
    if (n * (n + 1) / 2 == texels) return n;
  return 0;
}

std::vector<TexelCoord> texelLattice(size_t perEdge) {
  assert(perEdge >= 1);
  std::vector<TexelCoord> out(texelCount(perEdge));
  if (perEdge == 1) {
    out[0] = {1.0f / 3, 1.0f / 3};
    return out;
  }
  const float last = float(perEdge - 1);
  for (size_t r = 0; r < perEdge; ++r)
    for (size_t c = 0; c + r < perEdge; ++c) out[texelIndex(perEdge, r, c)] = {float(c) / last, float(r) / last};
  return out;
}

} // namespace btfx::format
