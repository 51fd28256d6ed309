#pragma once
// Decoding ahead of the camera on the decode path. Where the camera crosses a lattice cell, a new view
// sample comes in for every visible polygon at once: thousands of textures in one frame, a frame ten
// times the median. From how the camera and light directions moved in the object frame between the last
// two frames, DecodePrefetch predicts the lattice samples of the coming frames and picks the textures
// to decode ahead this frame: earliest need first, at the least steady rate that has every texture
// decoded by the frame that needs it. The picture does not change: a texture decoded ahead is the one
// the frame that uses it would have decoded. Its memory is bounded by the texture cache's slots: it
// never takes a slot the current frame uses. Frames of a deformed mesh and jumps are not predicted.
#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/frame_conditions.h"
#include "engine/render/texture_cache.h"
#include "shaders/layout.h"

namespace btfx::engine {

struct PrefetchOptions {
  bool enabled = true;
  double horizonDegrees = 45; // how far along the motion to look ahead (1.5 cells of a 30-degree lattice)
  int horizonFrames = 60;     // and at most this many frames
};

class DecodePrefetch {
public:
  explicit DecodePrefetch(PrefetchOptions options = {}) : options_(options) {}
  // For the frame whose conditions are `c` (with presence, as planned), after its own textures have
  // their slots: appends requests for textures of the coming frames to `requests`, each given a slot of
  // `cache`, and returns how many.
  size_t plan(std::span<const uint32_t> indices, const FrameConditions& c, TextureCache& cache,
              std::vector<gpu::DecodeRequest>& requests);
  void setOptions(const PrefetchOptions& options) { options_ = options, reset(); }
  // Forgets the motion (the next frame is not predicted).
  void reset() { camera_.reset(), light_.reset(); }

private:
  PrefetchOptions options_;
  std::optional<glm::dvec3> camera_, light_; // the last frame's directions, unit length
};

} // namespace btfx::engine
