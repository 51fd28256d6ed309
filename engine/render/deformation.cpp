#include "engine/render/deformation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/error.h"
#include "engine/render/mesh.h"
#include "engine/render/rotation_fit.h"

namespace btfx::engine {
namespace {

glm::dvec3 at(std::span<const float> p, uint32_t v) { return {p[3 * v], p[3 * v + 1], p[3 * v + 2]}; }

} // namespace

std::vector<glm::dmat3> vertexRotations(const format::Mesh& mesh, std::span<const float> deformed) {
  if (deformed.size() != mesh.positions.size())
    throw Failure(runtimeError("deformed mesh has " + std::to_string(deformed.size() / 3) + " vertices, the model " +
                               std::to_string(mesh.vertexCount())));
  const std::span<const float> original(mesh.positions);
  const std::vector<glm::dvec3> n0 = areaWeightedNormals(mesh, original), n1 = areaWeightedNormals(mesh, deformed);
  // Each vertex's pairs: its normal, then the edges to its neighbours (each triangle adds two).
  std::vector<std::vector<glm::dvec3>> before(mesh.vertexCount()), after(mesh.vertexCount());
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    before[v].push_back(n0[v]);
    after[v].push_back(n1[v]);
  }
  for (size_t t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.indices[3 * t + size_t(k)];
      for (int j = 1; j < 3; ++j) {
        const uint32_t w = mesh.indices[3 * t + size_t((k + j) % 3)];
        before[v].push_back(at(original, w) - at(original, v));
        after[v].push_back(at(deformed, w) - at(deformed, v));
      }
    }
  std::vector<glm::dmat3> rotations(mesh.vertexCount());
  for (size_t v = 0; v < mesh.vertexCount(); ++v) rotations[v] = fitRotation(before[v], after[v]).rotation;
  return rotations;
}

std::vector<float> twistPositions(std::span<const float> positions, double degreesPerUnit) {
  std::vector<float> out(positions.begin(), positions.end());
  for (size_t i = 0; i + 2 < out.size(); i += 3) {
    const double a = degreesPerUnit * positions[i + 1] * std::numbers::pi / 180.0;
    const double x = positions[i], z = positions[i + 2];
    // Right-handed rotation about +y, as the turntable turns.
    out[i] = float(std::cos(a) * x + std::sin(a) * z);
    out[i + 2] = float(-std::sin(a) * x + std::cos(a) * z);
  }
  return out;
}

std::vector<float> deformPositions(std::span<const float> positions, const Deformation& d) {
  std::vector<float> out(positions.begin(), positions.end());
  if (out.size() < 3) return out;
  double base = out[1];
  for (size_t i = 1; i < out.size(); i += 3) base = std::min(base, double(out[i]));
  if (d.squash != 0) {
    if (!(d.squash < 1)) throw Failure(runtimeError("deformPositions: squash " + std::to_string(d.squash) + " must be below 1"));
    const double height = 1.0 - d.squash, width = 1.0 / std::sqrt(height);
    for (size_t i = 0; i + 2 < out.size(); i += 3) {
      out[i] = float(width * out[i]);
      out[i + 1] = float(base + height * (out[i + 1] - base));
      out[i + 2] = float(width * out[i + 2]);
    }
  }
  if (d.bendDegPerUnit != 0) {
    // The line x = 0 of height h becomes an arc of radius r = 1 / k about (r, base): a point at (x, h)
    // goes to the arc's point at angle k h, x inward along the arc's normal. Lengths along y are kept.
    const double k = d.bendDegPerUnit * std::numbers::pi / 180.0, r = 1.0 / k;
    for (size_t i = 0; i + 2 < out.size(); i += 3) {
      const double x = out[i], h = out[i + 1] - base, a = k * h;
      out[i] = float(r - (r - x) * std::cos(a));
      out[i + 1] = float(base + (r - x) * std::sin(a));
    }
  }
  if (d.twistDegPerUnit != 0) out = twistPositions(out, d.twistDegPerUnit);
  return out;
}

} // namespace btfx::engine
