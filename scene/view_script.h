#pragma once
// Scripted runs of `btfx view`: a JSON file (its form in scenes/README.md, "View scripts") that says,
// frame by frame, what a user would do with the mouse and the keys, where the camera is put, when the
// window is resized, and which frames are written as screenshots. The viewer handles a script's input
// exactly as it handles the window's (scene/viewer.h), so a script tests what users press.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/vk/window_input.h"

namespace btfx::scene {

constexpr int kMaxScriptFrames = 1000000; // about 11 hours at 24 frames/s: a bound, not a use
constexpr int kMaxScriptWindow = 8192;    // pixels, as `btfx view --size`

// An explicit camera: the mouse's orbit camera put at `eye`, looking at `target` (which it orbits).
struct ScriptCamera {
  glm::dvec3 eye{0.0, 0.0, 1.0}, target{0.0};
  double fovYDeg = 40;
};

// What the script does at one frame, in this order: the camera is put, the window resized, the inputs
// handled one after the other (each as one frame's worth of window input), the frame drawn, then the
// screenshots written.
struct ScriptFrame {
  std::optional<ScriptCamera> camera;
  std::optional<std::array<int, 2>> resize;
  std::vector<engine::WindowInput> inputs;
  std::vector<std::filesystem::path> screenshots;
};

struct ViewScript {
  std::filesystem::path file;
  std::optional<double> stepSeconds; // scene seconds per frame; unset: the command's choice
  std::vector<ScriptFrame> frames;   // one per frame the run lasts
};

// Reads and checks a script: a missing file, bad JSON, an unknown key (with the near miss suggested),
// a wrong type, a key name that is no key, a frame past "frames", a screenshot that is not .png or
// .exr: Failure(Input) naming the file and the key ("events[2].keys[0]").
ViewScript readViewScript(const std::filesystem::path& path);

} // namespace btfx::scene
