// btfx view: real-time playback in a window (today: the built-in lit mesh, turning).
#include <chrono>
#include <cstdio>

#include "cli/command.h"
#include "engine/vk/device.h"
#include "engine/render/lit_mesh_pass.h"
#include "engine/vk/render_target.h"
#include "engine/vk/window.h"

namespace btfx::cli {

Command addViewCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("view", "Play back in a window (needs a display; use xvfb-run on a headless machine)");
  struct Options {
    std::vector<int> size{800, 600};
    int frames = 0;
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  app->add_option("--size", o->size, "Window width and height")->expected(2)->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_option("--frames", o->frames, "Close after this many frames (0: when the window is closed)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            engine::DeviceOptions options;
            options.validation = o->validate || engine::kValidationByDefault;
            options.windowExtensions = engine::openWindowSystem();
            auto device = engine::Device::create(options).take();
            {
              engine::Window window(*device, o->size[0], o->size[1], "btfx");
              engine::LitMeshScene scene = engine::defaultLitMeshScene(o->size[0], o->size[1]);
              engine::LitMeshPass pass(*device, scene.mesh);
              engine::RenderTarget target(*device, uint32_t(o->size[0]), uint32_t(o->size[1]));
              engine::FrameContext frames(*device); // two frames in flight
              const auto start = std::chrono::steady_clock::now();
              int frame = 0;
              for (; !window.shouldClose() && (o->frames == 0 || frame < o->frames); ++frame) {
                const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                const glm::mat4 turn = glm::mat4(glm::dmat4(glm::cos(0.5 * t), 0, -glm::sin(0.5 * t), 0, 0, 1, 0, 0,
                                                            glm::sin(0.5 * t), 0, glm::cos(0.5 * t), 0, 0, 0, 0, 1));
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
              // The last frames may still be in flight; the pass and target they use are destroyed next.
              frames.wait();
              const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
              std::printf("%d frames in %.2f s (%.1f frames/s) on %s\n", frame, seconds, frame / seconds, device->name().c_str());
            }
            device->throwOnValidationMessages();
          }};
}

} // namespace btfx::cli
