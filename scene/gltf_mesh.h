#pragma once
// glTF 2.0 meshes for scenes (.gltf with its buffers, or .glb), read with tinygltf (Debian's
// libtinygltf): every triangle primitive of every node of the default scene (all root nodes if none),
// placed by the node transforms, merged into one mesh with TEXCOORD_0 where every primitive has it; the
// first material's metallic-roughness factors and base-colour texture (an image file beside the glTF). Every accessor is checked against its buffer and every index against the
// vertices before use: a bad file is an Input error naming the file and the part at fault.
#include <filesystem>
#include <optional>

#include "engine/render/mesh.h"
#include "scene/scene.h"

namespace btfx::scene {

struct GltfMesh {
  engine::Mesh mesh; // with shading normals (the file's, or smooth ones where a primitive has none)
  std::optional<MaterialDesc> material; // the first primitive's material, if it has one
};

GltfMesh readGltfMesh(const std::filesystem::path& path);
// Whether a mesh file is glTF by its extension (.gltf or .glb, any case): what readGltfMesh reads.
bool isGltfFile(const std::filesystem::path& path);

} // namespace btfx::scene
