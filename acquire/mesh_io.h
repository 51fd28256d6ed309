#pragma once
// Reading triangle meshes from PLY (and the other formats OpenMesh reads): range scans, the platform's
// true meshes, meshes other tools wrote. Writing is capture::plyBytes.
#include <filesystem>

#include "capture/geometry/mesh.h"
#include "base/error.h"

namespace btfx::acquire {

// Reads path as a triangle mesh. A missing or unreadable file, a mesh with no triangles, a non-triangle
// face or a non-finite vertex is an input Error naming the file.
Result<capture::Mesh> readMesh(const std::filesystem::path& path);

} // namespace btfx::acquire
