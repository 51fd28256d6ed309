#pragma once
// The drawable mesh of a scene's conventional mesh entry, and its material: a built-in primitive, a file
// read through acquire::readMesh (PLY, OBJ, OFF, STL) with smooth shading normals, or a glTF 2.0 file
// (gltf_mesh.h) with its own normals and material (the scene's "material" wins).
#include <optional>

#include "engine/render/mesh.h"
#include "image/image_data.h"
#include "scene/scene.h"

namespace btfx::scene {

struct MeshAsset {
  engine::Mesh mesh;
  MaterialDesc material;
  bool closed = false; // a closed primitive wound outward (box, sphere, torus): drawn with back faces culled
  std::optional<image::ImageData> baseColorTexture; // the material's texture, read
};

// Failure(Input) naming the file for a mesh or texture that cannot be read, or a mesh with no faces.
MeshAsset loadMesh(const MeshObjectDesc& desc);

} // namespace btfx::scene
