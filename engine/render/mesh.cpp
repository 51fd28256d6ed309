#include "engine/render/mesh.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace btfx::engine {
namespace {

// Indices of a grid of (columns + 1) x rows vertices from vertex `first`, row after row: a closed surface
// repeats its first column (and the torus its first row) at the end, with the texture coordinate 1
// there, not 0.
void gridIndices(Mesh& m, uint32_t first, uint32_t columns, uint32_t rows) {
  const uint32_t stride = columns + 1;
  for (uint32_t j = 0; j + 1 < rows; ++j)
    for (uint32_t i = 0; i < columns; ++i) {
      const uint32_t a = first + j * stride + i, b = a + 1, c = a + stride, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, c, b, d, c}); // (b - a) x (c - a) points outward
    }
}

} // namespace

std::vector<gpu::MeshVertex> meshVertices(const Mesh& mesh) {
  std::vector<gpu::MeshVertex> out(mesh.vertexCount());
  for (size_t v = 0; v < out.size(); ++v) {
    const float* p = &mesh.positions[3 * v];
    const glm::vec2 uv = mesh.texcoords.empty() ? glm::vec2(0.0f) : glm::vec2(mesh.texcoords[2 * v], mesh.texcoords[2 * v + 1]);
    const glm::vec3 n = mesh.normals.empty() ? glm::vec3(0.0f) : glm::vec3(mesh.normals[3 * v], mesh.normals[3 * v + 1], mesh.normals[3 * v + 2]);
    out[v].position = glm::vec4(p[0], p[1], p[2], uv.x);
    out[v].normal = glm::vec4(n, uv.y);
  }
  return out;
}

Mesh makeTorus(float major, float minor, uint32_t majorSegments, uint32_t minorSegments) {
  Mesh m;
  const float tau = 2.0f * std::numbers::pi_v<float>;
  for (uint32_t j = 0; j <= minorSegments; ++j) {
    const float phi = tau * float(j % minorSegments) / float(minorSegments);
    for (uint32_t i = 0; i <= majorSegments; ++i) {
      const float theta = tau * float(i % majorSegments) / float(majorSegments);
      const glm::vec3 n(std::cos(phi) * std::sin(theta), std::sin(phi), std::cos(phi) * std::cos(theta));
      const glm::vec3 centre(major * std::sin(theta), 0.0f, major * std::cos(theta));
      const glm::vec3 p = centre + minor * n;
      m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
      m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
      m.texcoords.insert(m.texcoords.end(), {float(i) / float(majorSegments), float(j) / float(minorSegments)});
    }
  }
  gridIndices(m, 0, majorSegments, minorSegments + 1);
  return m;
}

Mesh makeSphere(float radius, uint32_t slices, uint32_t stacks) {
  Mesh m;
  const float pi = std::numbers::pi_v<float>;
  // Rows bottom to top: a pole is one vertex per slice (each with the texture coordinate of its
  // slice's middle), the rings between slices + 1 (the seam repeated); the image's top row at the north pole.
  const auto add = [&](uint32_t j, float i) {
    const float elevation = pi * (float(j) / float(stacks)) - pi / 2;
    const float azimuth = 2.0f * pi * (i < float(slices) ? i : 0.0f) / float(slices); // the seam's copy where it started
    const glm::vec3 n(std::cos(elevation) * std::sin(azimuth), std::sin(elevation), std::cos(elevation) * std::cos(azimuth));
    const glm::vec3 p = radius * n;
    m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
    m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
    m.texcoords.insert(m.texcoords.end(), {i / float(slices), 1.0f - float(j) / float(stacks)});
  };
  for (uint32_t i = 0; i < slices; ++i) add(0, float(i) + 0.5f);
  for (uint32_t j = 1; j < stacks; ++j)
    for (uint32_t i = 0; i <= slices; ++i) add(j, float(i));
  const uint32_t firstRing = slices, lastRing = slices + (stacks - 2) * (slices + 1), north = lastRing + slices + 1;
  for (uint32_t i = 0; i < slices; ++i) add(stacks, float(i) + 0.5f);
  for (uint32_t i = 0; i < slices; ++i) m.indices.insert(m.indices.end(), {i, firstRing + i + 1, firstRing + i});
  gridIndices(m, firstRing, slices, stacks - 1);
  for (uint32_t i = 0; i < slices; ++i) m.indices.insert(m.indices.end(), {lastRing + i, lastRing + i + 1, north + i});
  return m;
}

Mesh makePlane(float sizeX, float sizeZ) {
  Mesh m;
  const float x = 0.5f * sizeX, z = 0.5f * sizeZ;
  m.positions = {-x, 0, -z, -x, 0, z, x, 0, z, x, 0, -z};
  m.normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  m.texcoords = {0, 0, 0, 1, 1, 1, 1, 0}; // the image's top row along -z
  m.indices = {0, 1, 2, 0, 2, 3};         // counter-clockwise seen from +y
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
        m.texcoords.insert(m.texcoords.end(), {0.5f * (c.x + 1.0f), 0.5f * (1.0f - c.y)}); // the whole image on each face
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
