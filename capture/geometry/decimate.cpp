#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "capture/geometry/polygonize.h"

namespace btfx::capture {

Mesh decimate(const Mesh& mesh, int targetTriangles) {
  using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;
  OMesh om;
  std::vector<OMesh::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) handles.push_back(om.add_vertex(OMesh::Point(p.x, p.y, p.z)));
  for (const auto& t : mesh.triangles) om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);

  om.request_face_normals(); // the normal-flipping module needs them
  om.update_face_normals();
  OpenMesh::Decimater::DecimaterT<OMesh> decimater(om);
  OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
  decimater.add(quadric);
  decimater.add(flipping);
  decimater.module(quadric).unset_max_err();
  decimater.initialize();
  decimater.decimate_to_faces(0, size_t(targetTriangles));
  om.garbage_collection();

  Mesh out;
  out.positions.reserve(om.n_vertices());
  for (const auto& v : om.vertices()) {
    const OMesh::Point& p = om.point(v);
    out.positions.push_back({p[0], p[1], p[2]});
  }
  for (const auto& f : om.faces()) {
    std::array<uint32_t, 3> t{};
    int i = 0;
    for (const auto& v : om.fv_range(f)) t[size_t(i++)] = uint32_t(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

} // namespace btfx::capture
