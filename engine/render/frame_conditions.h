#pragma once
// The rendering conditions of one frame in the object's frame (paper 5.1): where the camera and the light
// are, the model's sampling lattices, per-vertex rotations of a deformed mesh, which textures exist and
// which triangles can be seen. The frame plan (frame_plan.h) turns them into samples.
#include <cstdint>
#include <functional>
#include <span>

#include <glm/glm.hpp>

#include "engine/render/sampling.h"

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

} // namespace btfx::engine
