#pragma once
// Decodes textures on the GPU from a texel basis and per-condition coefficients (decode_terms.comp.glsl):
// out[c][t] = dc[c] + sum_k coefficients[c][k] * basis[k][t]. SVD, TPE and Tucker models all reduce to
// this form once the view and light factors of the wanted conditions are multiplied out.
#include <span>
#include <vector>

#include "engine/vk/pipeline.h"
#include "engine/vk/shader.h"

namespace btfx::engine {

class Device;

struct DecodeProblem {
  uint32_t texels = 0, terms = 0, conditions = 0;
  std::span<const float> basis;        // terms x texels
  std::span<const float> coefficients; // conditions x terms
  std::span<const float> dc;           // conditions
};

class DecodePass {
public:
  explicit DecodePass(const Device& device);
  // Uploads, dispatches and reads back: conditions x texels floats. Sizes are checked against the spans
  // (Runtime error on a mismatch).
  std::vector<float> decode(const DecodeProblem& problem) const;

private:
  const Device* device_;
  Shader shader_;
  Pipeline pipeline_;
};

} // namespace btfx::engine
