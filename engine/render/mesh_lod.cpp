#include "engine/render/mesh_lod.h"

#include <cmath>
#include <numbers>

namespace btfx::engine {

namespace {

// How far inside a circle of `radius` a straight segment across `angle` (radians) of it reaches.
double gap(double radius, double angle) { return radius * (1.0 - std::cos(angle / 2.0)); }

constexpr uint32_t kSegments[] = {128, 96, 64, 48, 32, 24, 16, 12}; // about sqrt(2) apart

} // namespace

std::vector<MeshLevel> sphereLevels(float radius) {
  std::vector<MeshLevel> levels;
  for (const uint32_t slices : kSegments)
    if (slices <= 96) // the grid's cells are 2 pi / slices on a side: deepest at the middle of a diagonal
      levels.push_back({makeSphere(radius, slices, slices / 2), gap(radius, std::sqrt(2.0) * 2.0 * std::numbers::pi / double(slices))});
  return levels;
}

std::vector<MeshLevel> torusLevels(float major, float minor) {
  std::vector<MeshLevel> levels;
  for (const uint32_t around : kSegments)
    if (around >= 16) // a cell's middle lies inside both the ring's outer circle and the tube's circle
      levels.push_back({makeTorus(major, minor, around, around / 2),
                        gap(major + minor, 2.0 * std::numbers::pi / double(around)) + gap(minor, 4.0 * std::numbers::pi / double(around))});
  return levels;
}

std::vector<MeshLevel> singleLevel(Mesh mesh) {
  std::vector<MeshLevel> levels;
  levels.push_back({std::move(mesh), 0.0});
  return levels;
}

size_t coarsestLevelWithin(std::span<const double> chordErrors, double pixelsPerUnit, double tolerance) {
  size_t chosen = 0;
  for (size_t i = 0; i < chordErrors.size(); ++i)
    if (chordErrors[i] * pixelsPerUnit <= tolerance) chosen = i;
  return chosen;
}

} // namespace btfx::engine
