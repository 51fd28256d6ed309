#pragma once
// The triangle mesh carried by the raw database and the compressed model: polygon i is triangle i.
#include <cstdint>
#include <string>
#include <vector>

namespace btfx::format {

struct Mesh {
  std::vector<float> positions;  // x, y, z per vertex
  std::vector<uint32_t> indices; // three vertex indices per triangle
  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return indices.size() / 3; }
};

// Empty if the mesh is well formed; otherwise what is wrong (an index out of range, a NaN position).
std::string meshProblem(const Mesh& mesh);

} // namespace btfx::format
