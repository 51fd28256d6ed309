#include "engine/render/mesh.h"

#include <cmath>
#include <numbers>
#include <utility>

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

Mesh makePlane(float sizeX, float sizeZ) {
  Mesh m;
  const float x = 0.5f * sizeX, z = 0.5f * sizeZ;
  m.positions = {-x, 0, -z, -x, 0, z, x, 0, z, x, 0, -z};
  m.normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  m.indices = {0, 1, 2, 0, 2, 3}; // counter-clockwise seen from +y
  return m;
}

Mesh makeBox(float sizeX, float sizeY, float sizeZ) {
  Mesh m;
  const glm::vec3 half(0.5f * sizeX, 0.5f * sizeY, 0.5f * sizeZ);
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f}) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v); // keep u x v along n
      const uint32_t base = uint32_t(m.vertexCount());
      for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        const glm::vec3 p = half * (n + c.x * u + c.y * v);
        m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
        m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
      }
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  return m;
}

std::vector<glm::dvec3> areaWeightedNormals(const Mesh& mesh, std::span<const float> p) {
  const auto at = [&](uint32_t v) { return glm::dvec3(p[3 * v], p[3 * v + 1], p[3 * v + 2]); };
  std::vector<glm::dvec3> n(mesh.vertexCount(), glm::dvec3(0));
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    const glm::dvec3 face = glm::cross(at(b) - at(a), at(c) - at(a));
    n[a] += face, n[b] += face, n[c] += face;
  }
  return n;
}

void addShadingNormals(Mesh& mesh) {
  const std::vector<glm::dvec3> n = areaWeightedNormals(mesh, mesh.positions);
  mesh.normals.assign(mesh.positions.size(), 0.0f);
  for (size_t v = 0; v < n.size(); ++v) {
    const double length = glm::length(n[v]);
    if (length == 0) continue;
    for (int k = 0; k < 3; ++k) mesh.normals[3 * v + size_t(k)] = float(n[v][k] / length);
  }
}

} // namespace btfx::engine
