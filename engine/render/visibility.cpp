#include "engine/render/visibility.h"

namespace btfx::engine {

std::vector<uint8_t> visibleTriangles(std::span<const uint32_t> indices, std::span<const float> positions,
                                      const glm::dvec3& eye, const glm::mat4& objectToClip) {
  std::vector<uint8_t> visible(indices.size() / 3, 0);
  const glm::dmat4 toClip(objectToClip);
  for (size_t t = 0; t < visible.size(); ++t) {
    glm::dvec3 p[3];
    glm::dvec4 clip[3];
    for (size_t k = 0; k < 3; ++k) {
      const size_t v = indices[t * 3 + k];
      p[k] = {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
      clip[k] = toClip * glm::dvec4(p[k], 1.0);
    }
    // Counter-clockwise from outside: front-facing where the eye is on the normal's side.
    if (glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), eye - p[0]) <= 0) continue;
    // Outside when all three corners are beyond the same plane: -w <= x, y <= w, 0 <= z <= w.
    bool outside = false;
    for (int plane = 0; plane < 6 && !outside; ++plane) {
      outside = true;
      for (const glm::dvec4& q : clip) {
        const int axis = plane / 2;
        const double d = plane % 2 == 0 ? (axis == 2 ? q.z : q[axis] + q.w) : q.w - q[axis];
        if (d >= 0) outside = false;
      }
    }
    visible[t] = outside ? 0 : 1;
  }
  return visible;
}

} // namespace btfx::engine
