#pragma once
// Polygonising an implicit surface (negative inside) by marching tetrahedra over a regular grid: no case
// tables, and the shared Kuhn split of every cube makes the result closed and manifold.
#include <functional>

#include "capture/geometry/mesh.h"

namespace btfx::capture {

// Samples sdf on a grid of the given cell size over [lo, hi] (which must enclose the surface with a margin)
// and returns the zero set as a closed, outward-oriented triangle mesh whose vertices are then moved onto
// the surface by two Newton steps.
Mesh polygonize(const std::function<float(Vec3)>& sdf, Vec3 lo, Vec3 hi, float cell);

// Reduces mesh to at most targetTriangles by quadric edge collapses (OpenMesh), refusing collapses that
// flip a normal. The result keeps its topology (closed stays closed).
Mesh decimate(const Mesh& mesh, int targetTriangles);

} // namespace btfx::capture
