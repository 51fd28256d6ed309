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

} // namespace btfx::engine
