#pragma once
// The drawable mesh of a scene's conventional mesh entry, and its material: a built-in primitive, a file
// read through acquire::readMesh (PLY, OBJ, OFF, STL) with smooth shading normals, or a glTF 2.0 file
// (gltf_mesh.h) with its own normals and material (the scene's "material" wins). A sphere or a torus
// comes at levels of detail (engine/render/mesh_lod.h), which the renderer picks from by how large it
// appears; the other meshes have one level.
#include <optional>

#include "engine/render/mesh_lod.h"
#include "image/image_data.h"
#include "scene/scene.h"

namespace btfx::scene {

struct MeshAsset {
  std::vector<engine::MeshLevel> levels; // finest first
  MaterialDesc material;
  bool closed = false; // a closed primitive wound outward (box, sphere, torus): drawn with back faces culled
  bool convex = false; // a box, sphere or plane
  std::optional<image::ImageData> baseColorTexture; // the material's texture, read
  const engine::Mesh& mesh() const { return levels.front().mesh; } // the finest
};

// Failure(Input) naming the file for a mesh or texture that cannot be read, or a mesh with no faces.
MeshAsset loadMesh(const MeshObjectDesc& desc);

} // namespace btfx::scene
