#include "acquire/mesh_io.h"

#include <cmath>
#include <system_error>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace btfx::acquire {

Result<capture::Mesh> readMesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return inputError(name, "", "no such mesh file");

  using OMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
  OMesh om;
  OpenMesh::IO::Options options; // positions and faces only
  if (!OpenMesh::IO::read_mesh(om, name, options))
    return inputError(name, "", "not a mesh OpenMesh can read (PLY, OBJ, OFF, STL), or truncated");
  if (om.n_faces() == 0) return inputError(name, "face", "the mesh has no faces");

  capture::Mesh mesh;
  mesh.positions.reserve(om.n_vertices());
  for (const auto& v : om.vertices()) {
    const OMesh::Point& p = om.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return inputError(name, "vertex " + std::to_string(v.idx()), "not finite");
    mesh.positions.push_back({p[0], p[1], p[2]});
  }
  mesh.triangles.reserve(om.n_faces());
  for (const auto& f : om.faces()) {
    std::array<uint32_t, 3> t{};
    size_t i = 0;
    for (const auto& v : om.fv_range(f)) {
      if (i == 3) return inputError(name, "face " + std::to_string(f.idx()), "not a triangle");
      t[i++] = uint32_t(v.idx());
    }
    if (i != 3) return inputError(name, "face " + std::to_string(f.idx()), "not a triangle");
    mesh.triangles.push_back(t);
  }
  return mesh;
}

} // namespace btfx::acquire
