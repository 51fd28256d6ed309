#pragma once
// Deformation (paper 5.1): per-vertex rotations R_d from a mesh and a deformed copy of the same topology,
// fitted by Arun's method to the vertex normal and the directions of the vertex's edges before and after;
// and an analytic twist for scenes.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "format/mesh.h"

namespace btfx::engine {

// R_d per vertex, mapping the undeformed surface to the deformed one. `deformed` holds x, y, z per
// vertex of `mesh`. Degenerate edges are skipped; an isolated vertex gets the identity. A size mismatch
// is a Runtime error.
std::vector<glm::dmat3> vertexRotations(const format::Mesh& mesh, std::span<const float> deformed);

// The mesh twisted about the world y axis (through the origin) by `degreesPerUnit` per unit of height.
std::vector<float> twistPositions(std::span<const float> positions, double degreesPerUnit);

// The analytic deformations a scene animates (scenes/README.md), applied in this order: squash, bend, twist.
// Squash and bend are anchored at the mesh's lowest point, so that an object standing on a table stays on it.
struct Deformation {
  double squash = 0;          // height x (1 - squash), width and depth x 1 / sqrt(1 - squash): volume kept
  double bendDegPerUnit = 0;  // bent toward +x about an axis along z: the tangent turns this much per unit of height
  double twistDegPerUnit = 0; // as twistPositions
  bool identity() const { return squash == 0 && bendDegPerUnit == 0 && twistDegPerUnit == 0; }
};
std::vector<float> deformPositions(std::span<const float> positions, const Deformation& d);

} // namespace btfx::engine
