#pragma once
// Ground truth of a synthetic capture (capture/FORMAT.md "Ground truth"): the true mesh, the material,
// and noise-free images on and off the rig's lattice, each with the scene file that reproduces it.
#include <filesystem>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "capture/format/rig.h"
#include "capture/render/scene.h"
#include "capture/render/view_render.h"
#include "capture/synth/synth.h"
#include "base/progress.h"

namespace btfx::capture {

// The scene-file form of one view: {"camera": {"K", "world_to_camera", "image_size"}, "turntable_deg",
// "light": {"direction"}} with the light direction in the world frame.
nlohmann::json sceneJson(const ViewCamera& camera, const Eigen::Vector3d& lightWorld);

// Writes the ground truth into dir (a staging folder). scanToObject is null without a scan.
// captureName is the capture folder's name (truth.json points to it). Returns the number of views.
size_t writeTruth(const std::filesystem::path& dir, const std::string& captureName, const Scene& scene, const Rig& rig,
                  const SynthOptions& options, const Eigen::Matrix4d* scanToObject, Progress& progress);

} // namespace btfx::capture
