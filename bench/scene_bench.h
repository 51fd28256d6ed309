#pragma once
// Milliseconds per frame of a composed scene (scene/scene_renderer.h), per pass: CPU planning, then on
// the GPU the captured objects' decode, the shadow maps, the mesh draws and the captured objects' draws.
// Three variants of the scene are timed in the same run, frame by frame interleaved (the machine is
// noisy): its captured objects alone (no meshes, no shadows), the scene as given, and the scene with one
// more shadowed light; with a still camera (time 0) and with the animation playing. A benchmark, not a
// test: it times.
#include <functional>
#include <string>
#include <vector>

#include "engine/render/btf_model_pass.h"
#include "scene/scene.h"

namespace btfx::engine {
class Device;
}

namespace btfx::bench {

struct SceneBenchOptions {
  int width = 0, height = 0; // 0: the scene's size
  int frames = 20;           // timed frames per row (medians reported)
  int warmup = 3;            // untimed frames before the timed ones
  engine::RenderPath path = engine::RenderPath::Decode;
};

struct SceneBenchRow {
  std::string variant, camera; // "objects alone" / "scene" / "scene + 1 shadowed light"; still or playing
  size_t shadowedLights = 0;
  double medianMs = 0, p90Ms = 0; // whole frames
  double planMs = 0, decodeMs = 0, shadowMs = 0, meshMs = 0, btfMs = 0; // medians per pass
};

std::vector<SceneBenchRow> runSceneBench(const engine::Device& device, const scene::Scene& scene, const SceneBenchOptions& options,
                                         const std::function<void(const SceneBenchRow&)>& onRow = {});

std::string formatSceneBenchRow(const SceneBenchRow& row);
// The ratios the composition issue asks for: the scene against its objects alone, and the cost of an
// added shadowed light, still and playing.
std::string formatSceneBenchSummary(const std::vector<SceneBenchRow>& rows);
std::string formatSceneBenchCsv(const std::vector<SceneBenchRow>& rows);

} // namespace btfx::bench
