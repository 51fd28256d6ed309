// btfx view: real-time playback in a window. With a scene (scenes/README.md), its captured objects and
// meshes, played over its animation, with a camera the mouse drives; without one, the built-in lit mesh.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <optional>

#include "cli/command.h"
#include "engine/render/lit_mesh_pass.h"
#include "engine/vk/device.h"
#include "engine/vk/render_target.h"
#include "engine/vk/window.h"
#include "scene/scene_renderer.h"

namespace btfx::cli {
namespace {

constexpr const char* kControls =
    "controls: left drag orbit, right drag pan, wheel zoom, shift + left drag moves the first light; space play/pause, "
    "right/left step a frame, c next scene camera, a alpha on/off, f decode/factored path, s screenshot, h this help, "
    "escape quit\n";

// The mouse's camera: an orbit about a target, taken over from the scene's camera on the first drag.
struct FreeCamera {
  glm::dvec3 target{0.0};
  double azimuth = 0, elevation = 0, distance = 1, fovY = 40;

  static FreeCamera from(const engine::Camera& c, const glm::dvec3& target) {
    FreeCamera f;
    f.target = target;
    const glm::dvec3 d = c.position() - target;
    f.distance = std::max(glm::length(d), 1e-3);
    f.elevation = glm::degrees(std::asin(std::clamp(d.y / f.distance, -1.0, 1.0)));
    f.azimuth = glm::degrees(std::atan2(d.x, d.z));
    f.fovY = glm::degrees(2.0 * std::atan(0.5 * c.height / c.fy));
    return f;
  }
  engine::Camera camera(int width, int height) const {
    const double a = glm::radians(azimuth), e = glm::radians(elevation);
    const glm::dvec3 eye = target + distance * glm::dvec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
    engine::Camera c = engine::lookAtCamera(eye, target, {0, 1, 0}, fovY, width, height);
    c.nearPlane = std::max(1e-3, 0.01 * distance);
    c.farPlane = 100.0 * distance;
    return c;
  }
};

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
  engine::LitMeshPass pass(device, scene.mesh);
  engine::RenderTarget target(device, uint32_t(width), uint32_t(height));
  engine::FrameContext frames(device); // two frames in flight
  const auto start = std::chrono::steady_clock::now();
  int frame = 0;
  for (; !window.shouldClose() && (frameLimit == 0 || frame < frameLimit); ++frame) {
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
  std::string scene, camera, screenshot;
  std::vector<int> size;
  engine::RenderPath path = engine::RenderPath::Decode;
  int frames = 0;
  double step = 0; // seconds of scene time per frame; 0: the wall clock
  bool noAlpha = false;
};

void viewScene(const engine::Device& device, const ViewOptions& o) {
  const scene::Scene scene = scene::readScene(o.scene);
  scene::RenderOptions options;
  options.path = o.path;
  options.camera = o.camera;
  options.alpha = !o.noAlpha;
  auto renderer = std::make_unique<scene::SceneRenderer>(device, scene, options);
  const int width = o.size.empty() ? scene.width : o.size[0], height = o.size.empty() ? scene.height : o.size[1];
  engine::Window window(device, width, height, "btfx view");
  engine::FrameContext frames(device); // two frames in flight: frame N + 1 is planned while the GPU draws frame N
  std::printf("%s", kControls);
  std::optional<FreeCamera> free;
  size_t cameraIndex = 0;
  for (size_t i = 0; i < scene.cameras.size(); ++i)
    if (scene.cameras[i].name == o.camera) cameraIndex = i;
  bool playing = true;
  double t = 0;
  const double frameStep = 1.0 / scene.fps;
  const auto start = std::chrono::steady_clock::now();
  auto last = start, titled = start;
  FrameClock clock;
  size_t decoded = 0, screenshots = 0;
  int frame = 0;
  const auto screenshot = [&](const std::string& path) {
    frames.wait();
    image::writeImage(path, renderer->target().readback());
    std::printf("screenshot at %.3f s: %s\n", t, path.c_str());
  };
  for (; !window.shouldClose() && (o.frames == 0 || frame < o.frames); ++frame) {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    if (frame > 0) clock.add(std::chrono::duration<double>(now - start).count(), ms);
    if (frame > 0 && playing) t += o.step > 0 ? o.step : ms / 1000.0;
    if (scene.length() > 0 && t > scene.length()) t = std::fmod(t, scene.length()); // loops

    const engine::WindowInput in = window.takeInput();
    for (const engine::Key k : in.keys) {
      switch (k) {
      case engine::Key::Space: playing = !playing; break;
      case engine::Key::Right: playing = false, t += frameStep; break;
      case engine::Key::Left: playing = false, t = std::max(0.0, t - frameStep); break;
      case engine::Key::C:
        cameraIndex = (cameraIndex + 1) % scene.cameras.size();
        renderer->setCamera(cameraIndex);
        free.reset();
        std::printf("camera %s\n", scene.cameras[cameraIndex].name.c_str());
        break;
      case engine::Key::A: renderer->setAlpha(!renderer->alpha()); break;
      case engine::Key::F: {
        frames.wait();
        options.path = options.path == engine::RenderPath::Decode ? engine::RenderPath::Factored : engine::RenderPath::Decode;
        options.alpha = renderer->alpha();
        try {
          auto next = std::make_unique<scene::SceneRenderer>(device, scene, options);
          next->setCamera(cameraIndex);
          renderer = std::move(next);
          std::printf("%s path\n", engine::renderPathName(options.path));
        } catch (const Failure& f) {
          std::printf("cannot switch path: %s\n", f.error().describe().c_str());
          options.path = engine::RenderPath::Decode;
        }
        break;
      }
      case engine::Key::S: {
        char name[64];
        std::snprintf(name, sizeof name, "btfx-view-%04zu.png", screenshots++);
        screenshot(name);
        break;
      }
      case engine::Key::H: std::printf("%s", kControls); break;
      case engine::Key::Escape: return;
      }
    }
    const bool dragging = (in.left || in.right) && (in.dx != 0 || in.dy != 0);
    if ((dragging && !(in.left && in.shift)) || in.scroll != 0)
      if (!free) free = FreeCamera::from(renderer->cameraAt(t), renderer->focus(t));
    if (free) {
      if (in.left && !in.shift) free->azimuth -= 0.3 * in.dx, free->elevation = std::clamp(free->elevation + 0.3 * in.dy, -89.0, 89.0);
      if (in.right) {
        const engine::Camera c = free->camera(scene.width, scene.height);
        const glm::dmat3 r(c.worldToCamera); // rows: right, down, forward
        const double perPixel = free->distance / c.fy;
        free->target -= perPixel * (in.dx * glm::dvec3(r[0][0], r[1][0], r[2][0]) + in.dy * glm::dvec3(r[0][1], r[1][1], r[2][1]));
      }
      free->distance *= std::pow(0.9, in.scroll);
    }
    if (in.left && in.shift && !scene.lights.empty() && (in.dx != 0 || in.dy != 0)) {
      const glm::dvec3 d = scene.lights[0].directionAt(t);
      const double az = glm::degrees(std::atan2(d.x, d.z)) - 0.3 * in.dx;
      const double el = std::clamp(glm::degrees(std::asin(std::clamp(d.y, -1.0, 1.0))) + 0.3 * in.dy, -89.0, 89.0);
      renderer->setLightDirection(0, scene::directionFromAngles(az, el));
    }

    const engine::Camera camera = free ? free->camera(scene.width, scene.height) : renderer->cameraAt(t);
    scene::SceneFrameStats stats;
    window.frame(frames, renderer->target(), [&](engine::Frame& f) { renderer->record(f, t, camera, &stats); });
    decoded = stats.texturesDecoded;
    if (std::chrono::duration<double>(now - titled).count() > 0.5) {
      titled = now;
      const auto [median, worst] = clock.medianWorst();
      char title[256];
      std::snprintf(title, sizeof title, "btfx view %s: %.1f ms (worst %.1f), %zu textures decoded, %zu polygons, %s path, t %.2f s%s",
                    o.scene.c_str(), median, worst, decoded, renderer->btfPolygons(), engine::renderPathName(options.path), t,
                    playing ? "" : " (paused)");
      window.setTitle(title);
    }
  }
  if (!o.screenshot.empty()) screenshot(o.screenshot);
  frames.wait();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto [median, worst] = clock.medianWorst();
  std::printf("%d frames in %.2f s (%.1f frames/s; last second: median %.1f ms, worst %.1f ms) on %s\n", frame, seconds,
              frame / seconds, median, worst, device.name().c_str());
}

} // namespace

Command addViewCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("view", "Play back a scene in a window (needs a display; use xvfb-run on a headless machine)");
  struct Options {
    ViewOptions view;
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  ViewOptions& v = o->view;
  app->add_option("scene", v.scene, "Scene file (scenes/README.md); none: the built-in lit mesh");
  app->add_option("--size", v.size, "Window width and height (default: the scene's size, 800 600 without one)")->expected(2)
      ->check(CLI::Range(16, 8192));
  app->add_option("--frames", v.frames, "Close after this many frames (0: when the window is closed)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app->add_option("--camera", v.camera, "The scene camera to start with, by name");
  app->add_option("--path", v.path, "decode or factored (the f key switches)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, engine::RenderPath>{{"decode", engine::RenderPath::Decode},
                                                                                    {"factored", engine::RenderPath::Factored}}));
  app->add_option("--step", v.step, "Scene seconds per frame (for scripted runs; default: the wall clock)")->check(CLI::Range(0.0, 1e3));
  app->add_option("--screenshot", v.screenshot, "Write the last frame here when the viewer closes (.png or .exr)");
  app->add_flag("--no-alpha", v.noAlpha, "Start with the paper's alpha blend off (the a key switches)");
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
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
