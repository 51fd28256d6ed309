#pragma once
// Per-frame texture planning (paper 5.1): the rendering conditions at every vertex, their nine
// (view, light) lattice samples with weights, and the set of (polygon, view sample, light sample)
// textures the frame needs. A TextureCache gives each needed texture a slot, reusing slots that earlier
// frames decoded, so the compute pass decodes only what is new and nothing the frame does not use.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/sampling.h"
#include "shaders/layout.h"

namespace btfx::engine {

struct FrameConditions {
  DirectionLattice views, lights; // the model's database lattice (view and light samples)
  // Directions from the object centre toward the camera and toward the light, in the object frame
  // (the turntable frame; see capture/FORMAT.md). Need not be unit length.
  glm::dvec3 toCamera{0, 0, 1}, toLight{0, 1, 0};
  // Per-vertex rotation from the undeformed to the deformed surface (rotation_fit.h); empty: none. A
  // vertex looks its texture up with the directions rotated back, R_d^T d.
  std::span<const glm::dmat3> vertexRotations;
  // Whether a texture was captured; empty: every texture is present. Missing samples drop out and the
  // remaining weights are renormalised; a vertex whose nine samples are all missing takes the captured
  // texture nearest its conditions (sum of view and light angles) instead.
  std::function<bool(uint32_t polygon, uint32_t view, uint32_t light)> present;
  // Which triangles the frame can show (facing the camera, inside the view volume; visibleTriangles());
  // empty: all. The others get no samples, so nothing is decoded for them.
  std::span<const uint8_t> visible;
};

// 1 for each triangle (three indices each into positions, x y z per vertex, object frame) that faces a
// camera at `eye` (object frame) and is not wholly outside one plane of the view volume of
// `objectToClip`; 0 otherwise. Back faces are what the raster pass culls, so this drops nothing drawn.
std::vector<uint8_t> visibleTriangles(std::span<const uint32_t> indices, std::span<const float> positions,
                                      const glm::dvec3& eye, const glm::mat4& objectToClip);

// The nine samples of one vertex of one triangle: view sample, light sample, weight (renormalised over
// the samples that exist; 0 for a sample that is missing or negligible) and, in a FramePlan, the
// texture's cache slot.
struct VertexSamples {
  std::array<uint32_t, 9> view{}, light{}, slot{};
  std::array<float, 9> weight{};
};

// Assigns cache slots to textures. Slots of textures used in the current frame are never reused within
// it; otherwise the least recently used slot is taken (empty slots first). Every call is O(1): the
// slots form a list in order of use, most recent first.
class TextureCache {
public:
  explicit TextureCache(uint32_t slots);
  void beginFrame() { ++frame_; }
  // The slot of a texture; `fresh` is set when the texture must be decoded into it. Throws
  // Failure(Runtime) when one frame needs more textures than the cache has slots.
  uint32_t slotFor(uint32_t polygon, uint32_t view, uint32_t light, bool& fresh);
  // Empties a slot (its texture is no longer cached): for textures given slots in a frame that is then
  // not drawn, whose decodes never ran.
  void discard(uint32_t slot);
  uint32_t slots() const { return uint32_t(owner_.size()); }
  size_t resident() const { return map_.size(); }

private:
  static uint64_t key(uint32_t polygon, uint32_t view, uint32_t light) {
    return (uint64_t(polygon) << 32) | (uint64_t(view) << 16) | light;
  }
  uint64_t frame_ = 0;
  std::unordered_map<uint64_t, uint32_t> map_; // texture -> slot
  std::vector<uint64_t> owner_;                // slot -> texture key, or ~0
  std::vector<uint64_t> lastUsed_;             // slot -> frame
  std::vector<uint32_t> prev_, next_;          // the use list: slot -> neighbours (kNone at the ends)
  uint32_t head_ = 0, tail_ = 0;               // most and least recently used slot
  void unlink(uint32_t slot);                  // takes a slot out of the use list
  void touch(uint32_t slot);                   // moves a slot to the head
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
