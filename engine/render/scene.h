#pragma once
// Scene files (scenes/README.md): a calibrated camera, a turntable angle, a directional light and the
// compressed model to draw. Every bad field is an Input error naming the file and the field.
#include <filesystem>
#include <string>

#include "engine/render/btf_view.h"

namespace btfx::engine {

struct Scene {
  BtfView view;
  std::filesystem::path model; // resolved against the scene file's folder; empty if the scene names none
  double twistDegreesPerUnit = 0; // "twist_deg_per_unit": an analytic twist about +y (0: none)
  // "deformed_mesh": a mesh file with the model's topology, the deformed surface to draw (relative to the
  // scene file; empty: none). Read by the command (any format acquire::readMesh reads).
  std::filesystem::path deformedMesh;
};

Scene readScene(const std::filesystem::path& path);

} // namespace btfx::engine
