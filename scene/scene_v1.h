#pragma once
// Scene files version 1 (scenes/README.md, "Version 1"), read into the version 2 description, and the
// calibrated camera both versions share. Internal to scene/.
#include <filesystem>

#include "base/json.h"
#include "engine/render/camera.h"
#include "scene/scene.h"

namespace btfx::scene {

// "K" and "world_to_camera" of `f` (and "image_size" when `withSize`): K = [fx,0,cx, 0,fy,cy, 0,0,1]
// with fx, fy in (0, 1e7] and cx, cy within 1e7 pixels; a rigid world_to_camera, translation within 1e6.
engine::Camera calibratedCamera(const JsonField& f, bool withSize = false);

Scene readVersion1(const JsonField& root, const std::filesystem::path& path);

} // namespace btfx::scene
