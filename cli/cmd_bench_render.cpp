// btfx bench render: milliseconds per frame of a compressed model (bench/render_bench.h) or of a composed
// scene, per pass (bench/scene_bench.h), printed row by row and as CSV. A benchmark, not a test.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "bench/render_bench.h"
#include "bench/scene_bench.h"
#include "cli/command.h"
#include "engine/vk/device.h"
#include "format/model_file.h"
#include "format/model_format.h"

namespace btfx::cli {

Command addBenchRenderCommand(CLI::App& root) {
  struct Options {
    std::string model, csv;
    std::vector<int> size{1280, 720};
    bench::RenderBenchOptions render;
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  bench::RenderBenchOptions& b = o->render;
  CLI::App* app = root.get_subcommand("bench")->add_subcommand(
      "render", "Milliseconds per frame of a compressed model (decode and factored paths, still and moving camera), or of a "
                "composed scene per pass (its captured objects alone, as given, and with one more shadowed light)");
  app->add_option("model", o->model, "Compressed model (btfx compress), or a scene file (.json, scenes/README.md)")->required();
  app->add_option("--size", o->size, "Frame width and height")->expected(2)->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_option("--frames", b.frames, "Timed frames per row (the median is reported)")->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app->add_option("--warmup", b.warmup, "Untimed frames before each row")->capture_default_str()->check(CLI::Range(0, 1000));
  app->add_option("--degrees-per-frame", b.degreesPerFrame, "Camera orbit per frame for the moving rows")->capture_default_str();
  app->add_option("--azimuth", b.azimuth, "Camera azimuth (degrees, object frame) of the first frame")->capture_default_str();
  app->add_option("--elevation", b.elevation, "Camera elevation (degrees)")->capture_default_str()->check(CLI::Range(-89.0, 89.0));
  app->add_option("--terms", b.terms, "Also time the model cut to each of these term counts")->check(CLI::Range(1, 4096));
  app->add_option("--paths", b.paths, "Render paths to time (comma-separated or repeated)")->capture_default_str()->delimiter(',')
      ->check(CLI::IsMember({"decode", "factored"}));
  app->add_flag("!--no-prefetch", b.prefetch,
               "Decode only what each frame uses: no decoding ahead of the moving camera (engine/render/decode_prefetch.h)");
  app->add_option("--csv", o->csv, "Also write the table as CSV here");
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer (slower)");
  return {app, [o] {
            if (std::filesystem::path(o->model).extension() == ".json") {
              const scene::Scene scene = scene::readScene(o->model);
              engine::DeviceOptions options;
              options.validation = o->validate;
              auto device = engine::Device::create(options).take();
              std::vector<bench::SceneBenchRow> rows;
              for (const std::string& path : o->render.paths) {
                bench::SceneBenchOptions sb;
                sb.width = o->size[0], sb.height = o->size[1];
                sb.frames = o->render.frames, sb.warmup = o->render.warmup;
                sb.path = path == "factored" ? engine::RenderPath::Factored : engine::RenderPath::Decode;
                std::printf("%s, %s path, %dx%d on %s:\n", o->model.c_str(), path.c_str(), sb.width, sb.height, device->name().c_str());
                const std::vector<bench::SceneBenchRow> r = bench::runSceneBench(*device, scene, sb, [](const bench::SceneBenchRow& row) {
                  std::fputs(bench::formatSceneBenchRow(row).c_str(), stdout);
                  std::fflush(stdout);
                });
                std::fputs(bench::formatSceneBenchSummary(r).c_str(), stdout);
                rows.insert(rows.end(), r.begin(), r.end());
              }
              device->throwOnValidationMessages();
              if (!o->csv.empty()) {
                const std::string csv = bench::formatSceneBenchCsv(rows);
                writeTextAtomic(o->csv, csv);
              }
              return;
            }
            const std::unique_ptr<format::ModelFile> file = format::ModelFile::open(o->model).take(); // its header for the summary
            engine::DeviceOptions options;
            options.validation = o->validate;
            auto device = engine::Device::create(options).take();
            bench::RenderBenchOptions render = o->render;
            render.width = o->size[0];
            render.height = o->size[1];
            const auto print = [](const bench::RenderBenchRow& r) {
              std::fputs(bench::formatRenderBenchRow(r).c_str(), stdout);
              std::fflush(stdout);
            };
            const bench::RenderBenchResult result = bench::runRenderBench(*device, std::filesystem::path(o->model), render, print);
            std::fputs(bench::formatRenderBenchSummary(o->model, file->info(), render, result).c_str(), stdout);
            device->throwOnValidationMessages();
            if (!o->csv.empty()) {
              const std::string csv = bench::formatRenderBenchCsv(result.rows);
              writeTextAtomic(o->csv, csv);
            }
          }};
}

} // namespace btfx::cli
