// btfx view: real-time playback in a window. With a scene (scenes/README.md), its captured objects and
// meshes, played over its animation, with a camera the mouse drives; with a model or database alone,
// that object orbited (scene/model_scene.h); without either, the built-in lit mesh.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "cli/command.h"
#include "engine/render/lit_mesh_pass.h"
#include "engine/vk/device.h"
#include "engine/vk/render_target.h"
#include "engine/vk/window.h"
#include "image/image_data.h"
#include "scene/model_scene.h"
#include "scene/view_script.h"
#include "scene/viewer.h"

namespace btfx::cli {
namespace {

constexpr double kMaxAdvanceSeconds = 0.1; // of scene time a frame on the wall clock advances

// Frame times of the last second: median and worst.
struct FrameClock {
  std::deque<std::pair<double, double>> frames; // (time s, ms)
  void add(double now, double ms) {
    frames.emplace_back(now, ms);
    while (!frames.empty() && frames.front().first < now - 1.0) frames.pop_front();
  }
  std::pair<double, double> medianWorst() const {
    std::vector<double> ms;
    for (const auto& f : frames) ms.push_back(f.second);
    if (ms.empty()) return {0, 0};
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms.back()};
  }
};

void viewLitMesh(const engine::Device& device, int width, int height, int frameLimit) {
  engine::Window window(device, width, height, "btfx");
  engine::LitMeshScene scene = engine::defaultLitMeshScene(width, height);
  engine::LitMeshPass pass(device, scene.mesh, window.targetFormat());
  engine::RenderTarget target(device, uint32_t(width), uint32_t(height), false, window.targetFormat());
  engine::FrameContext frames(device); // two frames in flight
  const auto start = std::chrono::steady_clock::now();
  int frame = 0;
  for (; !window.shouldClose() && (frameLimit == 0 || frame < frameLimit); ++frame) {
    window.poll();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const glm::mat4 turn = glm::mat4(glm::dmat4(glm::cos(0.5 * t), 0, -glm::sin(0.5 * t), 0, 0, 1, 0, 0, glm::sin(0.5 * t), 0,
                                                glm::cos(0.5 * t), 0, 0, 0, 0, 1));
    gpu::LitMeshConstants constants{};
    constants.viewProjection = scene.camera.viewProjection() * turn;
    constants.lightDirection = glm::vec4(glm::normalize(scene.lightDirection), 0.0f);
    constants.albedo = glm::vec4(scene.albedo, scene.ambient);
    window.frame(frames, target, [&](engine::Frame& f) {
      target.begin(f.cmd(), scene.background);
      pass.draw(f.cmd(), constants);
      target.end(f.cmd());
    });
  }
  frames.wait(); // the last frames may still be in flight; the pass and target they use are destroyed next
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d frames in %.2f s (%.1f frames/s) on %s\n", frame, seconds, frame / seconds, device.name().c_str());
}

struct ViewOptions {
  std::string scene, camera, screenshot, scriptFile, frameTimes;
  // Read from `scene` and scriptFile before the window system is opened.
  std::optional<scene::Scene> sceneData;
  bool bareModel = false; // sceneData is a modelScene()
  std::optional<scene::ViewScript> script;
  std::vector<int> size;
  engine::RenderPath path = engine::RenderPath::Decode;
  int frames = 0;
  double step = 0; // seconds of scene time per frame; 0: the wall clock
  bool noAlpha = false;
  bool floatFrame = false; // draw RGBA32F and blit, as before the window's own format was drawn
};

void viewScene(const engine::Device& device, const ViewOptions& o) {
  const scene::Scene& scene = *o.sceneData;
  const std::optional<scene::ViewScript>& script = o.script;
  scene::RenderOptions options;
  options.path = o.path;
  options.camera = o.camera;
  options.alpha = !o.noAlpha;
  const int width = o.size.empty() ? scene.width : o.size[0], height = o.size.empty() ? scene.height : o.size[1];
  engine::Window window(device, width, height, "btfx view");
  // The window's 8-bit sRGB format: a quarter of the bytes to clear and blend, and a copy instead of a
  // converting blit to show it.
  options.colorFormat = o.floatFrame ? engine::RenderTarget::kColorFormat : window.targetFormat();
  scene::Viewer viewer(device, scene, options);
  if (o.bareModel) viewer.frameModel();
  engine::FrameContext frames(device); // two frames in flight: frame N + 1 is planned while the GPU draws frame N
  std::printf("%s", scene::Viewer::controls());
  // A script is reproducible: its step_s, else --step, else one scene frame per frame.
  double step = o.step;
  int frameLimit = o.frames;
  if (script) {
    step = script->stepSeconds ? *script->stepSeconds : step > 0 ? step : 1.0 / scene.fps;
    const int scripted = int(script->frames.size());
    frameLimit = frameLimit > 0 ? std::min(frameLimit, scripted) : scripted;
  }
  const auto start = std::chrono::steady_clock::now();
  auto last = start, titled = start;
  FrameClock clock;
  std::vector<double> runMs; // every frame after the first one's decoding
  std::string timesCsv = "frame,ms,scene_s\n"; // --frame-times: the time since the previous frame, the scene time
  int frame = 0;
  for (; !window.shouldClose() && (frameLimit == 0 || frame < frameLimit); ++frame) {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    if (frame > 0) clock.add(std::chrono::duration<double>(now - start).count(), ms);
    // The first frame decodes every texture it sees; a frame is presented, and so waited for, by the next
    // one (engine/vk/window.h), so that wait lands in frame 2's time.
    if (frame > 2) runMs.push_back(ms);
    // On the wall clock a slow frame (the first frame's loading, a burst of decoding) advances the scene by
    // at most kMaxAdvanceSeconds: a hitch holds the animation rather than jumping the camera to where every
    // texture is new, which would make the next frame slow too.
    if (frame > 0) viewer.advance(step > 0 ? step : std::min(ms / 1000.0, kMaxAdvanceSeconds));
    if (!o.frameTimes.empty()) timesCsv += std::to_string(frame) + "," + std::to_string(ms) + "," + std::to_string(viewer.time()) + "\n";

    window.poll();
    bool quit = !viewer.handle(window.takeInput(), frames);
    const scene::ScriptFrame* scripted = script ? &script->frames[size_t(frame)] : nullptr;
    if (scripted && !quit) {
      if (scripted->camera) viewer.setCamera(*scripted->camera);
      if (scripted->resize) {
        window.resize((*scripted->resize)[0], (*scripted->resize)[1]);
        window.poll();
      }
      for (const engine::WindowInput& in : scripted->inputs)
        if (!quit) quit = !viewer.handle(in, frames);
    }
    if (quit) break;
    viewer.resize(int(window.extent().width), int(window.extent().height), frames); // the targets follow the window
    window.frame(frames, viewer.target(), [&](engine::Frame& f) { viewer.record(f); });
    if (scripted)
      for (const std::filesystem::path& shot : scripted->screenshots) viewer.screenshot(shot, frames);
    if (std::chrono::duration<double>(now - titled).count() > 0.5) {
      titled = now;
      const auto [median, worst] = clock.medianWorst();
      window.setTitle(viewer.title(o.scene, median, worst));
    }
  }
  if (!o.screenshot.empty()) viewer.screenshot(o.screenshot, frames);
  if (!o.frameTimes.empty()) writeTextAtomic(o.frameTimes, timesCsv);
  frames.wait();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto [median, worst] = clock.medianWorst();
  std::printf("title: %s\n", viewer.title(o.scene, median, worst).c_str());
  std::sort(runMs.begin(), runMs.end());
  const auto rank = [&](double q) { return runMs.empty() ? 0.0 : runMs[std::min(runMs.size() - 1, size_t(q * double(runMs.size())))]; };
  std::printf("%d frames in %.2f s (%.1f frames/s; last second: median %.1f ms, worst %.1f ms; after the first frame: "
              "median %.1f ms, p99 %.1f ms, worst %.1f ms) on %s\n",
              frame, seconds, frame / seconds, median, worst, rank(0.5), rank(0.99), runMs.empty() ? 0.0 : runMs.back(),
              device.name().c_str());
}

} // namespace

Command addViewCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "view", "Play back a scene or a model in a window (needs a display; use xvfb-run on a headless machine)");
  struct Options {
    ViewOptions view;
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  ViewOptions& v = o->view;
  app->add_option("scene", v.scene,
                  "Scene file (.json, scenes/README.md), or a compressed model (.btfm) or raw database (.btfdb) alone, "
                  "orbited once in 10 s; none: the built-in lit mesh");
  app->add_option("--size", v.size, "Window width and height (default: the scene's size, 800 600 without one)")->expected(2)
      ->check(CLI::Range(16, 8192));
  app->add_option("--frames", v.frames, "Close after this many frames (0: when the window is closed)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app->add_option("--camera", v.camera, "The scene camera to start with, by name");
  app->add_option("--path", v.path, "decode or factored (the f key switches)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, engine::RenderPath>{{"decode", engine::RenderPath::Decode},
                                                                                    {"factored", engine::RenderPath::Factored}}));
  app->add_option("--step", v.step, "Scene seconds per frame (for scripted runs; default: the wall clock)")->check(CLI::Range(0.0, 1e3));
  app->add_option("--screenshot", v.screenshot,
                  "Write the last frame here when the viewer closes (.png or .exr; 8-bit codes unless --float-frame)");
  app->add_option("--script", v.scriptFile,
                  "Drive the viewer from a JSON script (scenes/README.md, View scripts): mouse drags, wheel, keys, "
                  "cameras, window sizes and screenshots at given frames; closes after the script's last frame");
  app->add_option("--frame-times", v.frameTimes,
                  "Write every frame's time here when the viewer closes (CSV: frame, ms since the previous frame, scene "
                  "seconds)");
  app->add_flag("--no-alpha", v.noAlpha, "Start with the paper's alpha blend off (the a key switches)");
  app->add_flag("--float-frame", v.floatFrame,
                "Draw frames in linear RGBA32F, as btfx render does, and convert them to the window's format (slower; "
                "for .exr screenshots at full precision). Default: draw in the window's 8-bit sRGB format");
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            // Read before the window system and the device: a bad scene or script fails at once (exit 2,
            // naming the file and the key), display or not.
            ViewOptions& view = o->view;
            if (!view.scriptFile.empty()) {
              if (view.scene.empty()) throw Failure(inputError("", "--script", "a script drives a scene: give SCENE"));
              view.script = scene::readViewScript(view.scriptFile);
            }
            if (!view.scene.empty()) {
              view.bareModel = image::lowerExtension(view.scene) != ".json";
              view.sceneData = view.bareModel ? scene::modelScene(view.scene) : scene::readScene(view.scene);
            }
            engine::DeviceOptions options;
            options.validation = o->validate || engine::kValidationByDefault;
            options.windowExtensions = engine::openWindowSystem();
            auto device = engine::Device::create(options).take();
            if (o->view.scene.empty()) {
              const std::vector<int> size = o->view.size.empty() ? std::vector<int>{800, 600} : o->view.size;
              viewLitMesh(*device, size[0], size[1], o->view.frames);
            } else {
              viewScene(*device, o->view);
            }
            device->throwOnValidationMessages();
          }};
}

} // namespace btfx::cli
