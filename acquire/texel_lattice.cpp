#include "acquire/texel_lattice.h"

#include <cassert>

namespace btfx::acquire {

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

capture::Vec3 texelPoint(const capture::Mesh& mesh, size_t triangle, TexelCoord s) {
  const auto& t = mesh.triangles[triangle];
  const capture::Vec3 v0 = mesh.positions[t[0]], v1 = mesh.positions[t[1]], v2 = mesh.positions[t[2]];
  return v0 * (1 - s.s0 - s.s1) + v1 * s.s0 + v2 * s.s1;
}

} // namespace btfx::acquire
