// btfx bench load: what a user waits for before the first frame of a model or raw database
// (bench/load_bench.h). A benchmark, not a test.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/load_bench.h"
#include "cli/command.h"

namespace btfx::cli {

Command addBenchLoadCommand(CLI::App& root) {
  struct Options {
    std::string file;
    std::vector<int> size{384, 384};
    std::string path = "decode";
    bench::LoadBenchOptions load;
  };
  auto o = std::make_shared<Options>();
  bench::LoadBenchOptions& b = o->load;
  CLI::App* app = root.get_subcommand("bench")->add_subcommand(
      "load", "Time to the first frame of a compressed model or raw database (device, open, passes, each frame), the bytes "
              "of the file read and the process's memory");
  app->add_option("file", o->file, "Compressed model (btfx compress) or raw database (btfx acquire)")->required()->check(CLI::ExistingFile);
  app->add_option("--size", o->size, "Frame width and height")->expected(2)->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_option("--frames", b.frames, "Frames to draw, the camera orbiting between them")->capture_default_str()->check(CLI::Range(1, 10000));
  app->add_option("--degrees-per-frame", b.degreesPerFrame, "Camera orbit between frames")->capture_default_str();
  app->add_option("--azimuth", b.azimuth, "Camera azimuth of the first frame (degrees, object frame)")->capture_default_str();
  app->add_option("--elevation", b.elevation, "Camera elevation (degrees)")->capture_default_str()->check(CLI::Range(-89.0, 89.0));
  app->add_option("--path", o->path, "Render path")->capture_default_str()->check(CLI::IsMember({"decode", "factored"}));
  app->add_flag("--validate", b.validate, "Run with the Vulkan validation layer (slower)");
  return {app, [o] {
            bench::LoadBenchOptions options = o->load;
            options.width = o->size[0], options.height = o->size[1];
            options.path = o->path == "factored" ? engine::RenderPath::Factored : engine::RenderPath::Decode;
            const bench::LoadBenchResult r = bench::runLoadBench(o->file, options);
            std::fputs(bench::formatLoadBench(o->file, r).c_str(), stdout);
          }};
}

} // namespace btfx::cli
