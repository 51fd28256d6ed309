// btfx render: a scene (scenes/README.md), headless, to one PNG (8-bit sRGB) or EXR (linear float) image,
// or to an image sequence over the scene's animation.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "base/progress.h"
#include "cli/command.h"
#include "engine/vk/device.h"
#include "image/image_data.h"
#include "image/video_writer.h"
#include "scene/scene_renderer.h"

namespace btfx::cli {

Command addRenderCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("render", "Render a scene (scenes/README.md) headless to a PNG or EXR image, or to an image sequence");
  struct Options {
    std::string scene, out, model, database, camera, video, format = "png";
    engine::RenderPath path = engine::RenderPath::Decode;
    bool validate = false, transparent = false, noAlpha = false;
    double time = 0, start = 0, step = 0;
    int frames = 0;
    std::vector<int> size;
  };
  auto o = std::make_shared<Options>();
  app->add_option("scene", o->scene, "Scene file (JSON)")->required();
  app->add_option("-o,--output", o->out,
                  "Image to write: .png (8-bit sRGB) or .exr (linear half RGBA, premultiplied, and Z: camera-space depth); "
                  "with --frames, a folder for frame_NNNN images")
      ->required();
  app->add_option("--model", o->model, "Compressed model to draw (replaces the source of the scene's one captured object)");
  app->add_option("--database", o->database, "Draw a raw BTF database instead, uncompressed (the reference; decode path only)")
      ->excludes("--model");
  app->add_option("--path", o->path, "decode: textures decoded into a cache, then blended; factored: each fragment sums the terms")
      ->transform(CLI::CheckedTransformer(std::map<std::string, engine::RenderPath>{{"decode", engine::RenderPath::Decode},
                                                                                    {"factored", engine::RenderPath::Factored}}));
  app->add_option("--camera", o->camera, "The scene camera to render through, by name (default: the first)");
  app->add_option("--time", o->time, "Seconds into the scene's animation (one image)")->check(CLI::Range(0.0, 1e6));
  app->add_option("--frames", o->frames, "Render N frames into the folder -o names: from --start (0), --step apart (1 / fps)")
      ->check(CLI::Range(1, 100000))
      ->excludes("--time");
  app->add_option("--start", o->start, "With --frames: the time of the first frame, in seconds")->check(CLI::Range(0.0, 1e6))->needs("--frames");
  app->add_option("--step", o->step, "With --frames: seconds between frames (default 1 / the scene's fps)")
      ->check(CLI::Range(1e-6, 1e6))->needs("--frames");
  app->add_option("--size", o->size, "Image width and height instead of the scene's image_size (a preview, a test)")
      ->expected(2)->check(CLI::Range(1, 16384));
  app->add_option("--video", o->video,
                  "With --frames: also write the frames as a video (.mp4, .mkv or .avi through OpenCV's VideoWriter) at the "
                  "scene's fps")
      ->needs("--frames");
  app->add_option("--format", o->format, "Image format of a --frames sequence")->check(CLI::IsMember({"png", "exr"}));
  app->add_flag("--transparent", o->transparent,
                "Leave the frame transparent (alpha 0) where nothing is drawn: for compositing, and for "
                "`btfx diff --covered` against a photograph");
  app->add_flag("--no-alpha", o->noAlpha, "Draw opaque even where the model has alpha (paper 5.2 blending off)");
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            scene::Scene scene = scene::readScene(o->scene);
            if (!o->size.empty()) scene.width = o->size[0], scene.height = o->size[1];
            const double step = o->step > 0 ? o->step : 1.0 / scene.fps;
            scene::RenderOptions options;
            options.path = o->path;
            options.alpha = !o->noAlpha;
            options.camera = o->camera;
            options.model = o->model;
            options.database = o->database;
            options.transparent = o->transparent;
            // EXR carries depth (a Z channel) for compositing elsewhere; PNG has no room for it.
            options.depth = o->frames > 0 ? o->format == "exr" : image::lowerExtension(o->out) == ".exr";
            engine::DeviceOptions device;
            device.validation = o->validate || engine::kValidationByDefault;
            auto vulkan = engine::Device::create(device).take();
            const auto t0 = std::chrono::steady_clock::now();
            scene::SceneRenderer renderer(*vulkan, scene, options);
            const auto t1 = std::chrono::steady_clock::now();
            std::string drawn;
            for (const auto& p : renderer.sources()) drawn += (drawn.empty() ? "" : ", ") + p.string();
            if (drawn.empty()) drawn = "meshes only";
            if (o->frames == 0) {
              const image::ImageData image = renderer.render(o->time);
              const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
              image::writeImage(o->out, image);
              std::printf("rendered %s (%zu polygons) %dx%d through the %s path in %.1f ms: %s\n", drawn.c_str(),
                          renderer.btfPolygons(), image.width, image.height, engine::renderPathName(o->path), ms, o->out.c_str());
            } else {
              const std::filesystem::path dir = o->out;
              std::error_code ec;
              std::filesystem::create_directories(dir, ec);
              if (ec) throw Failure(inputError(o->out, "", "cannot create the folder: " + ec.message()));
              std::unique_ptr<image::VideoWriter> video;
              if (!o->video.empty()) video = std::make_unique<image::VideoWriter>(o->video, scene.fps, renderer.width(), renderer.height());
              Progress progress("render", uint64_t(o->frames));
              double ms = 0;
              for (int i = 0; i < o->frames; ++i) {
                const auto f0 = std::chrono::steady_clock::now();
                const image::ImageData image = renderer.render(o->start + double(i) * step);
                ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count();
                char name[32];
                std::snprintf(name, sizeof name, "frame_%04d.%s", i, o->format.c_str());
                image::writeImage(dir / name, image);
                if (video) video->write(image);
                progress.advance();
              }
              if (video) video->finish();
              std::printf("rendered %d frames of %s (%zu polygons) %dx%d from %g s, %g s apart, through the %s path, %.1f ms a frame "
                          "(loading %.0f ms): %s\n",
                          o->frames, drawn.c_str(), renderer.btfPolygons(), renderer.width(), renderer.height(), o->start, step,
                          engine::renderPathName(o->path), ms / o->frames,
                          std::chrono::duration<double, std::milli>(t1 - t0).count(), o->out.c_str());
              if (video) std::printf("wrote %d frames at %g fps: %s\n", video->frames(), scene.fps, o->video.c_str());
            }
            vulkan->throwOnValidationMessages();
          }};
}

} // namespace btfx::cli
