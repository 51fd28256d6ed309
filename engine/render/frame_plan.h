#pragma once
// Per-frame texture planning (paper 5.1): the nine (view, light) lattice samples with weights at every
// triangle corner for a frame's conditions (frame_conditions.h), and the set of (polygon, view sample,
// light sample) textures the frame needs. The texture cache (texture_cache.h) gives each needed texture a
// slot, reusing slots that earlier frames decoded, so the compute pass decodes only what is new and
// nothing the frame does not use.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/render/frame_conditions.h"
#include "engine/render/texture_cache.h"
#include "shaders/layout.h"

namespace btfx::engine {

// Sample weights below this contribute under 1/1000 of an 8-bit level to a 255-level texel; they come
// from round-off on lattice points, and skipping them saves a decode.
constexpr float kNegligibleSampleWeight = 1e-6f;

// The nine samples of one vertex of one triangle: view sample, light sample, weight (renormalised over
// the samples that exist; 0 for a sample that is missing or negligible) and, in a FramePlan, the
// texture's cache slot.
struct VertexSamples {
  std::array<uint32_t, 9> view{}, light{}, slot{};
  std::array<float, 9> weight{};
};

struct FramePlan {
  std::vector<VertexSamples> samples;        // [triangle * 3 + corner]
  std::vector<gpu::DecodeRequest> requests;  // textures to decode this frame
  size_t texturesUsed = 0;                   // distinct textures the frame references
};

// The samples of every triangle corner, [triangle * 3 + corner], for a mesh given as vertex indices
// (three per triangle). Views are numbered v = i_vtheta * N_vphi + i_vphi and lights
// l = i_ltheta * N_lphi + i_lphi, as in the model. The factored path needs only these.
std::vector<VertexSamples> sampleCorners(std::span<const uint32_t> indices, const FrameConditions& conditions);

// sampleCorners plus a cache slot for every sample that is used: the decode path's plan.
FramePlan planFrame(std::span<const uint32_t> indices, const FrameConditions& conditions, TextureCache& cache);

} // namespace btfx::engine
