#include "compress/packing.h"

#include <algorithm>
#include <cassert>

namespace btfx::compress {

Tensor pack(Method m, const Grid& g, std::span<const float> values) {
  assert(values.size() == g.texels * g.textures());
  Tensor a(packedDims(m, g));
  const size_t textures = g.textures();
  // A transpose (texture-major samples to texel-major rows) in blocks of textures: a block's cache lines
  // of samples (64 textures x 64 bytes) stay in L1 while its texels are written row by row, where one
  // pass over all textures per texel read every line from L2 (a third of a paper-size tensor's packing
  // and checking time went there).
  constexpr size_t kBlock = 64;
  for (size_t t0 = 0; t0 < textures; t0 += kBlock) {
    const size_t t1 = std::min(textures, t0 + kBlock);
    for (size_t i = 0; i < g.texels; ++i)
      for (size_t t = t0; t < t1; ++t) a.data[i * textures + t] = double(values[t * g.texels + i]);
  }
  return a;
}

std::vector<double> textureMeans(const Tensor& a) {
  const size_t texels = a.dims[0], textures = a.size() / texels;
  std::vector<double> dc(textures, 0.0);
  for (size_t i = 0; i < texels; ++i)
    for (size_t t = 0; t < textures; ++t) dc[t] += a.data[i * textures + t];
  for (double& v : dc) v /= double(texels);
  return dc;
}

void subtractDc(Tensor& a, std::span<const double> dc) {
  const size_t texels = a.dims[0], textures = a.size() / texels;
  assert(dc.size() == textures);
  for (size_t i = 0; i < texels; ++i)
    for (size_t t = 0; t < textures; ++t) a.data[i * textures + t] -= dc[t];
}

} // namespace btfx::compress
