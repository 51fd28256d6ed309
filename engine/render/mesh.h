#pragma once
// The analytic primitives that test scenes draw, as format::Mesh with shading normals, and their
// vertices in the layout the lit pass pulls (shaders/layout.h MeshVertex). Winding: counter-clockwise
// seen from outside.
#include <cstdint>
#include <vector>

#include "format/mesh.h"
#include "shaders/layout.h"

namespace btfx::engine {

using format::Mesh;

// One MeshVertex per vertex (position.w = 1, normal.w = 0; a zero normal where the mesh has none).
std::vector<gpu::MeshVertex> meshVertices(const Mesh& mesh);

// A torus about the y axis: ring radius `major`, tube radius `minor`; segments around each circle.
Mesh makeTorus(float major, float minor, uint32_t majorSegments, uint32_t minorSegments);
// A UV sphere of `radius` about the origin.
Mesh makeSphere(float radius, uint32_t slices, uint32_t stacks);

} // namespace btfx::engine
