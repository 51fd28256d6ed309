#include "compress/packing.h"

#include <cassert>

namespace btfx::compress {

Tensor pack(Method m, const Grid& g, std::span<const float> values) {
  assert(values.size() == g.texels * g.textures());
  Tensor a(packedDims(m, g));
  const size_t textures = g.textures();
  // Texel-major writes: the strided reads touch one cache line per texture, which stay cached across
  // texels (textures x 64 bytes), where texture-major writes would stride the whole tensor.
  for (size_t i = 0; i < g.texels; ++i)
    for (size_t t = 0; t < textures; ++t) a.data[i * textures + t] = double(values[t * g.texels + i]);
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
