#include "scene/mesh_assets.h"

#include <cmath>
#include <string>

#include "acquire/mesh_io.h"
#include "base/error.h"
#include "scene/gltf_mesh.h"

namespace btfx::scene {

namespace {

MeshAsset shape(const MeshObjectDesc& desc) {
  using P = MeshObjectDesc::Primitive;
  const glm::vec3 s(desc.size);
  switch (desc.primitive) {
  case P::Plane: return {engine::singleLevel(engine::makePlane(s.x, s.z)), desc.material, false, true};
  case P::Box: return {engine::singleLevel(engine::makeBox(s.x, s.y, s.z)), desc.material, true, true};
  case P::Sphere: return {engine::sphereLevels(s.x), desc.material, true, true};
  case P::Torus: return {engine::torusLevels(s.x, s.y), desc.material, true, false};
  case P::None: break;
  }
  if (isGltfFile(desc.file)) {
    GltfMesh g = readGltfMesh(desc.file);
    return {engine::singleLevel(std::move(g.mesh)), desc.materialGiven || !g.material ? desc.material : *g.material};
  }
  const capture::Mesh read = acquire::readMesh(desc.file).take();
  engine::Mesh mesh;
  mesh.positions.reserve(read.positions.size() * 3);
  for (const capture::Vec3& p : read.positions) mesh.positions.insert(mesh.positions.end(), {p.x, p.y, p.z});
  mesh.indices.reserve(read.triangles.size() * 3);
  for (const auto& t : read.triangles) mesh.indices.insert(mesh.indices.end(), {t[0], t[1], t[2]});
  engine::addShadingNormals(mesh);
  return {engine::singleLevel(std::move(mesh)), desc.material};
}

} // namespace

MeshAsset loadMesh(const MeshObjectDesc& desc) {
  MeshAsset asset = shape(desc);
  if (!asset.material.baseColorTexture.empty()) {
    if (asset.mesh().texcoords.size() != 2 * asset.mesh().vertexCount())
      throw Failure(inputError(desc.file.string(), "TEXCOORD_0", "the material has a base-colour texture but the mesh no texture coordinates"));
    asset.baseColorTexture = image::readImage(asset.material.baseColorTexture);
    for (size_t i = 0; i < asset.baseColorTexture->rgba.size(); ++i)
      if (!std::isfinite(asset.baseColorTexture->rgba[i]))
        throw Failure(inputError(asset.material.baseColorTexture.string(), "pixels",
                                 "pixel " + std::to_string(i / 4) + " is not finite (NaN or infinity)"));
  }
  return asset;
}

} // namespace btfx::scene
