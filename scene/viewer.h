#pragma once
// A scene's interactive playback, without the window: what input does to the camera, the light, the
// scene time and the render options, and what a frame draws. `btfx view` feeds it the window's input
// (engine/vk/window.h) and a script's (scene/view_script.h) through the one handle(), so scripted runs
// test what users press. Frames are recorded into a caller's FrameContext (frames in flight).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "engine/vk/frame_context.h"
#include "engine/vk/window_input.h"
#include "scene/scene_renderer.h"
#include "scene/view_script.h"

namespace btfx::scene {

// The mouse's camera: an orbit about a target, taken over from the scene's camera on the first drag.
struct OrbitCamera {
  glm::dvec3 target{0.0};
  double azimuth = 0, elevation = 0, distance = 1, fovY = 40; // degrees, world units

  // The orbit that sees what `c` sees, about `target`.
  static OrbitCamera from(const engine::Camera& c, const glm::dvec3& target);
  engine::Camera camera(int width, int height) const;
};

class Viewer {
public:
  // Loads the scene's models and meshes (Failure(Input) as SceneRenderer's); `log` gets one line per
  // switch and screenshot.
  Viewer(const engine::Device& device, const Scene& scene, const RenderOptions& options, std::FILE* log = stdout);

  // Applies one frame's worth of input: drags orbit (left), pan (right) and move light 0 (shift + left),
  // the wheel zooms, keys: space play/pause, right/left step a frame (pausing), c the next scene camera,
  // a alpha, f decode/factored path, m the next of each object's models (where the scene names several: one per
  // compression method, say), s a screenshot (btfx-view-NNNN.png), h the controls. Returns false
  // for escape (quit). `frames` is waited for where a switch replaces what frames in flight use.
  bool handle(const engine::WindowInput& in, engine::FrameContext& frames);
  // For a scene::modelScene(): fits its orbit camera to the loaded object (frameModelScene()).
  void frameModel();
  // Puts the mouse's camera at a script's explicit camera.
  void setCamera(const ScriptCamera& camera);
  // Advances the scene time by `seconds` while playing (the animation loops).
  void advance(double seconds);
  // Renders at width x height from the next frame on (the window's size); waits for `frames` first.
  void resize(int width, int height, engine::FrameContext& frames);
  // Records this frame (the time and camera as they are now) into target().
  void record(engine::Frame& frame);
  // Waits for `frames`, reads the last frame drawn back and writes it (temporary + rename).
  void screenshot(const std::filesystem::path& path, engine::FrameContext& frames);

  engine::RenderTarget& target() { return renderer_->target(); }
  double time() const { return t_; }
  bool playing() const { return playing_; }
  // The window title: frame time median and worst (ms, measured by the caller), textures decoded in the
  // last frame, cache fill, captured polygons, the models' size and terms, the path and the time.
  std::string title(const std::string& name, double medianMs, double worstMs) const;

  static const char* controls(); // one paragraph, for the terminal

private:
  void switchPath(engine::FrameContext& frames);
  void switchModels(engine::FrameContext& frames);
  // A renderer of scene_ with `options` that takes over this one's camera, size and light; Failure as
  // SceneRenderer's.
  std::unique_ptr<SceneRenderer> rebuild(const RenderOptions& options) const;
  void dragLight(double dx, double dy);

  const engine::Device* device_;
  Scene scene_;
  RenderOptions options_;
  std::FILE* log_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::optional<OrbitCamera> orbit_;          // set once the mouse or a script took over the camera
  std::optional<glm::dvec3> lightDirection_;  // light 0 where a drag left it (kept across path switches)
  size_t cameraIndex_ = 0;
  bool playing_ = true;
  double t_ = 0;
  size_t screenshots_ = 0;
  SceneFrameStats stats_; // the last frame's
};

} // namespace btfx::scene
