// btfx demo: the main job on the embedded default. The whole pipeline on the built-in post box
// (bench/demo.h): capture, acquisition, compression and rendering, each stage's speed against its error
// (report.csv), with the paper's Table 2 on synthetic polygons beside it.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/demo.h"
#include "capture/objects/object.h"
#include "cli/command.h"

namespace btfx::cli {

Command addDemoCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("demo", "Run the whole pipeline on the built-in default and write images and a report");
  struct Options {
    std::string out = "btfx-demo";
    std::vector<int> size{640, 480};
    bench::DemoOptions demo;
  };
  auto o = std::make_shared<Options>();
  app->add_option("-o,--out", o->out, "Output folder")->capture_default_str();
  app->add_option("--size", o->size, "Image width and height")->expected(2)->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_option("--polygons", o->demo.polygons, "Synthetic polygons for the compression stages (the paper used 100)")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  app->add_option("--mesh-polygons", o->demo.meshPolygons, "Polygons of the acquired post box mesh (the paper used 5000)")
      ->capture_default_str()->check(CLI::Range(50, 100000));
  app->add_option("--object", o->demo.objects,
                  "Built-in objects to capture, acquire and compress, comma-separated (the scenes in scenes/ use all three)")
      ->delimiter(',')->check(CLI::IsMember(capture::builtinObjectNames()))->capture_default_str();
  app->add_flag("--objects-only", o->demo.objectsOnly,
               "Only capture, acquire, compress and render the objects (the models scenes/ uses): no Table 2, GPU decode "
               "check, lit mesh or composed scene");
  app->add_flag("--validate", o->demo.validation, "Run with the Vulkan validation layer");
  return {app, [o] {
            bench::DemoOptions options = o->demo;
            options.out = o->out;
            options.width = o->size[0];
            options.height = o->size[1];
            const bench::DemoReport report =
                bench::runDemo(options, [](const std::string& text) { std::fputs(text.c_str(), stdout); });
            std::fputs(bench::formatDemoStages(report.stages).c_str(), stdout);
            std::string files;
            for (const std::string& object : options.objects) {
              const bench::DemoObjectFiles f = bench::demoObjectFiles("", object);
              files += f.capture.string() + "/ (and " + f.truth.string() + "/), " + f.database.string() + " (+ .ply), " +
                       f.model.string() + ", " + f.image("lattice_0").string() + ", " + f.image("novel_0").string() + ",\n";
            }
            const bool post = std::find(options.objects.begin(), options.objects.end(), "postbox") != options.objects.end();
            std::printf("wrote %s:\n%s%s%sreport.csv\n", options.out.c_str(), files.c_str(),
                        options.objectsOnly ? "" : "table2.csv, lit_mesh.png, ",
                        post && !options.objectsOnly ? "scene.json, scene_0000.png, scene_0001.png, " : "");
            if (report.validationMessages != 0)
              throw Failure(runtimeError(std::to_string(report.validationMessages) + " Vulkan validation messages"));
          }};
}

} // namespace btfx::cli
