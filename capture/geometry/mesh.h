#pragma once
// An indexed triangle mesh (counter-clockwise seen from outside), its smooth shading normals, and a
// binary PLY writer that MeshLab and Blender open. This is the mesh of geometry processing (the
// built-in objects, polygonising, decimation, carving, ICP, the ray tracer), in Vec3 arithmetic; the
// files and the engine carry format::Mesh (format/mesh.h), flat arrays, and acquisition converts once
// when it writes the database.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "capture/geometry/vec3.h"

namespace btfx::capture {

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
};

// One shading normal per triangle corner (3 per triangle): the area-weighted average of the normals of
// the triangles around the corner's vertex that are within creaseDeg of this triangle's normal, so that
// smooth parts shade smoothly while creases (a can's rim) stay sharp.
std::vector<Vec3> cornerNormals(const Mesh& mesh, float creaseDeg);

// Binary little-endian PLY: vertex x y z (float), optional per-vertex normal nx ny nz (float) and colour
// red green blue (uchar), face vertex_indices (uchar count, int indices). normals/colours: empty or one per vertex.
std::vector<std::byte> plyBytes(const Mesh& mesh, const std::vector<Vec3>& normals = {},
                                const std::vector<std::array<uint8_t, 3>>& colours = {});

// Area-weighted vertex normals (one per vertex).
std::vector<Vec3> vertexNormals(const Mesh& mesh);

// Centre and radius of the bounding sphere about the bounding-box centre.
void boundingSphere(const Mesh& mesh, Vec3& centre, float& radius);

} // namespace btfx::capture
