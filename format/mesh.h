#pragma once
// The triangle mesh of btfx's files and of everything the engine draws: flat arrays, as the raw database
// and the compressed model carry it (polygon i is triangle i) and as the GPU pulls it. capture::Mesh
// (capture/geometry/mesh.h) is the one other mesh type, for geometry processing.
#include <cstdint>
#include <string>
#include <vector>

namespace btfx::format {

struct Mesh {
  std::vector<float> positions;  // x, y, z per vertex
  std::vector<uint32_t> indices; // three vertex indices per triangle
  // Shading normals, x y z per vertex, or empty: conventional meshes the lit pass draws have them; the
  // files do not store them (a BTF object's shading is in its textures).
  std::vector<float> normals;
  // Texture coordinates, u v per vertex (glTF's convention: v = 0 at the image's top row), or empty: CG
  // meshes with a base-colour texture have them; the files do not store them.
  std::vector<float> texcoords;
  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return indices.size() / 3; }
};

// Empty if the mesh is well formed; otherwise what is wrong (an index out of range, a NaN position).
std::string meshProblem(const Mesh& mesh);

} // namespace btfx::format
