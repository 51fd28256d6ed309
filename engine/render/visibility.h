#pragma once
// Which triangles a frame can show, so that nothing is sampled or decoded for the others.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace btfx::engine {

// 1 for each triangle (three indices each into positions, x y z per vertex, object frame) that faces a
// camera at `eye` (object frame) and is not wholly outside one plane of the view volume of
// `objectToClip`; 0 otherwise. Back faces are what the raster pass culls, so this drops nothing drawn.
std::vector<uint8_t> visibleTriangles(std::span<const uint32_t> indices, std::span<const float> positions,
                                      const glm::dvec3& eye, const glm::mat4& objectToClip);

} // namespace btfx::engine
