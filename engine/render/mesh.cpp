#include "engine/render/mesh.h"

#include <cmath>
#include <numbers>

namespace btfx::engine {
namespace {

// Indices of a (columns x rows) grid of vertices, wrapped in u, and in v too unless `poles`: then the
// first and last rows are single points (a sphere's poles) and the triangles that would collapse there
// are left out.
void gridIndices(Mesh& m, uint32_t columns, uint32_t rows, bool poles) {
  const uint32_t quadRows = poles ? rows - 1 : rows;
  for (uint32_t j = 0; j < quadRows; ++j)
    for (uint32_t i = 0; i < columns; ++i) {
      const uint32_t i1 = (i + 1) % columns, j1 = (j + 1) % rows;
      const uint32_t a = j * columns + i, b = j * columns + i1, c = j1 * columns + i, d = j1 * columns + i1;
      // (b - a) x (c - a) points outward.
      if (!(poles && j == 0)) m.indices.insert(m.indices.end(), {a, b, c});
      if (!(poles && j + 1 == quadRows)) m.indices.insert(m.indices.end(), {b, d, c});
    }
}

} // namespace

std::vector<gpu::MeshVertex> meshVertices(const Mesh& mesh) {
  std::vector<gpu::MeshVertex> out(mesh.vertexCount());
  for (size_t v = 0; v < out.size(); ++v) {
    const float* p = &mesh.positions[3 * v];
    out[v].position = glm::vec4(p[0], p[1], p[2], 1.0f);
    if (!mesh.normals.empty()) out[v].normal = glm::vec4(mesh.normals[3 * v], mesh.normals[3 * v + 1], mesh.normals[3 * v + 2], 0.0f);
  }
  return out;
}

Mesh makeTorus(float major, float minor, uint32_t majorSegments, uint32_t minorSegments) {
  Mesh m;
  const float tau = 2.0f * std::numbers::pi_v<float>;
  for (uint32_t j = 0; j < minorSegments; ++j) {
    const float phi = tau * float(j) / float(minorSegments);
    for (uint32_t i = 0; i < majorSegments; ++i) {
      const float theta = tau * float(i) / float(majorSegments);
      const glm::vec3 n(std::cos(phi) * std::sin(theta), std::sin(phi), std::cos(phi) * std::cos(theta));
      const glm::vec3 centre(major * std::sin(theta), 0.0f, major * std::cos(theta));
      const glm::vec3 p = centre + minor * n;
      m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
      m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
    }
  }
  gridIndices(m, majorSegments, minorSegments, false);
  return m;
}

Mesh makeSphere(float radius, uint32_t slices, uint32_t stacks) {
  Mesh m;
  const float pi = std::numbers::pi_v<float>;
  for (uint32_t j = 0; j <= stacks; ++j) {
    const float elevation = pi * (float(j) / float(stacks)) - pi / 2; // -90 .. 90 degrees, bottom first
    for (uint32_t i = 0; i < slices; ++i) {
      const float azimuth = 2.0f * pi * float(i) / float(slices);
      const glm::vec3 n(std::cos(elevation) * std::sin(azimuth), std::sin(elevation), std::cos(elevation) * std::cos(azimuth));
      const glm::vec3 p = radius * n;
      m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
      m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
    }
  }
  gridIndices(m, slices, stacks + 1, true);
  return m;
}

} // namespace btfx::engine
