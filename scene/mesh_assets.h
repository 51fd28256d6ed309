#pragma once
// The drawable mesh of a scene's conventional mesh entry: a built-in primitive, or a file read through
// acquire::readMesh (PLY, OBJ, OFF, STL) with smooth shading normals.
#include "engine/render/mesh.h"
#include "scene/scene.h"

namespace btfx::scene {

// Failure(Input) naming the file for a mesh that cannot be read or has no faces.
engine::Mesh loadMesh(const MeshObjectDesc& desc);

} // namespace btfx::scene
