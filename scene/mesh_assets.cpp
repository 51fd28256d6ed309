#include "scene/mesh_assets.h"

#include "acquire/mesh_io.h"

namespace btfx::scene {

engine::Mesh loadMesh(const MeshObjectDesc& desc) {
  using P = MeshObjectDesc::Primitive;
  const glm::vec3 s(desc.size);
  switch (desc.primitive) {
  case P::Plane: return engine::makePlane(s.x, s.z);
  case P::Box: return engine::makeBox(s.x, s.y, s.z);
  case P::Sphere: return engine::makeSphere(s.x, 48, 24);
  case P::Torus: return engine::makeTorus(s.x, s.y, 64, 32);
  case P::None: break;
  }
  const capture::Mesh read = acquire::readMesh(desc.file).take();
  engine::Mesh mesh;
  mesh.positions.reserve(read.positions.size() * 3);
  for (const capture::Vec3& p : read.positions) mesh.positions.insert(mesh.positions.end(), {p.x, p.y, p.z});
  mesh.indices.reserve(read.triangles.size() * 3);
  for (const auto& t : read.triangles) mesh.indices.insert(mesh.indices.end(), {t[0], t[1], t[2]});
  engine::addShadingNormals(mesh);
  return mesh;
}

} // namespace btfx::scene
