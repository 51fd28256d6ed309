#include "format/mesh.h"

#include <cmath>

namespace btfx::format {

std::string meshProblem(const Mesh& mesh) {
  if (mesh.positions.size() % 3) return "positions are not whole xyz triples";
  if (mesh.indices.size() % 3) return "indices are not whole triangles";
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) return "normals are not one per vertex";
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != 2 * mesh.vertexCount()) return "texture coordinates are not one pair per vertex";
  for (size_t i = 0; i < mesh.texcoords.size(); ++i)
    if (!std::isfinite(mesh.texcoords[i])) return "texture coordinate " + std::to_string(i / 2) + " is not finite";
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (!std::isfinite(mesh.positions[i])) return "vertex " + std::to_string(i / 3) + " is not finite";
  for (size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= mesh.vertexCount())
      return "triangle " + std::to_string(i / 3) + " names vertex " + std::to_string(mesh.indices[i]) +
             " of " + std::to_string(mesh.vertexCount());
  return {};
}

} // namespace btfx::format
