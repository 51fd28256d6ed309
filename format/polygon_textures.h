#pragma once
// All textures of one polygon: what the raw database stores per polygon record and what compression
// consumes, one polygon at a time.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "format/grid.h"

namespace btfx::format {

struct PolygonTextures {
  Grid grid;
  size_t channels = 3;
  // values[(channel * textures + texture) * texels + texel]; a missing texture's samples are 0.
  std::vector<float> values;
  // present[texture]: 1 if captured, 0 if missing (occluded lamp, polygon not visible).
  std::vector<uint8_t> present;
  // Optional per-texel alpha (paper section 5.2), alpha[texture * texels + texel] in [0, 1]; empty if none.
  std::vector<float> alpha;

  std::span<const float> channel(size_t c) const {
    return {values.data() + c * grid.textures() * grid.texels, grid.textures() * grid.texels};
  }
  std::span<float> channel(size_t c) {
    return {values.data() + c * grid.textures() * grid.texels, grid.textures() * grid.texels};
  }
};

} // namespace btfx::format
