#pragma once
// The analytic primitives that test scenes draw, as format::Mesh with shading normals and texture
// coordinates (each face of a box or plane holds the whole image; a sphere's and a torus's wrap once
// around each circle), and their
// vertices in the layout the lit pass pulls (shaders/layout.h MeshVertex). Winding: counter-clockwise
// seen from outside.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "format/mesh.h"
#include "shaders/layout.h"

namespace btfx::engine {

using format::Mesh;

// One MeshVertex per vertex: texture u, v in position.w, normal.w (0 where the mesh has none); a zero
// normal where the mesh has none.
std::vector<gpu::MeshVertex> meshVertices(const Mesh& mesh);

// A torus about the y axis: ring radius `major`, tube radius `minor`; segments around each circle.
Mesh makeTorus(float major, float minor, uint32_t majorSegments, uint32_t minorSegments);
// A UV sphere of `radius` about the origin.
Mesh makeSphere(float radius, uint32_t slices, uint32_t stacks);
// A plane of size x by z in y = 0, facing +y, centred on the origin.
Mesh makePlane(float sizeX, float sizeZ);
// A box of size x, y, z centred on the origin; each face has its own vertices (flat normals).
Mesh makeBox(float sizeX, float sizeY, float sizeZ);

// Area-weighted vertex normals (not normalised) of `mesh`'s triangles at `positions` (x y z per vertex).
std::vector<glm::dvec3> areaWeightedNormals(const Mesh& mesh, std::span<const float> positions);
// Fills mesh.normals with the normalised area-weighted normals (smooth shading of a mesh read from a file).
void addShadingNormals(Mesh& mesh);

} // namespace btfx::engine
