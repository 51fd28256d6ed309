// btfx bench report: speed against error, end to end (bench/report.h), as report.md, CSV files and
// gnuplot plots; the written report checks itself (every table filled, every plot drawn, no NaN).
#include <cstdio>
#include <memory>
#include <string>

#include "bench/report.h"
#include "cli/command.h"

namespace btfx::cli {

Command addBenchReportCommand(CLI::App& root) {
  auto o = std::make_shared<bench::ReportOptions>();
  auto out = std::make_shared<std::string>();
  auto capture = std::make_shared<std::string>();
  CLI::App* app = root.get_subcommand("bench")->add_subcommand(
      "report", "Speed against error, end to end: acquisition, compression over methods and thresholds, rendering "
                "per path, as report.md, CSV files and plots");
  app->add_option("-o,--output", *out, "Report folder: report.md, *.csv, plots/*.png (and the gnuplot scripts)")->required();
  app->add_flag("--quick", o->quick, "The small rig, small images, few polygons and frames: a smoke run of a few minutes");
  app->add_option("--object", o->object, "Built-in object to synthesise (postbox, can, bear)")
      ->check(CLI::IsMember({"postbox", "can", "bear"}));
  app->add_option("--capture", *capture, "A synthetic capture set with its DIR-truth beside it, instead of synthesising one")
      ->check(CLI::ExistingDirectory)
      ->excludes("--object");
  app->add_option("--size", o->size, "Capture image size when synthesising (default 384; --quick 96)")->check(CLI::Range(32, 4096));
  app->add_option("--polygons", o->polygons, "Polygons of the acquired mesh (default 300; --quick 60)")->check(CLI::Range(16, 200000));
  app->add_option("--sweep-polygons", o->sweepPolygons,
                  "Polygons, spread evenly over the mesh, that the threshold sweep compresses (default 60; --quick 20)")
      ->check(CLI::Range(1, 200000));
  app->add_option("--methods", o->methods, "Methods, comma-separated (default all: svd, tpe3, tpe4, tucker, tpe3+lumchroma, "
                                           "tpe3+refine, tpe3+weighted, tpe3+dcfactored, tpe3+bits, tpe3+compact, tpe3+colour; by name only: "
                                           "tpe3+compact+refine, best+compact+zstd, best+compact+refine+zstd, colour+compact+zstd)")
      ->delimiter(',');
  app->add_option("--thresholds", o->thresholds,
                  "Stopping-rule thresholds as multiples of the paper's squared-error target, comma-separated (default "
                  "4,2,1,0.5,0.25: RSS per texture 30 to 7.5; 1 is always added)")
      ->delimiter(',');
  app->add_option("--frames", o->frames, "Timed frames per render row (default 10; --quick 2)")->check(CLI::Range(1, 1000));
  app->add_option("--factored-frames", o->factoredFrames, "Timed frames per factored-path row (default a third of --frames, at least 1)")
      ->check(CLI::Range(1, 1000));
  app->add_option("--repeats", o->repeats, "Repeats of the render timings (default 3; --quick 1)")->check(CLI::Range(1, 100));
  app->add_flag("--keep-work", o->keepWork, "Keep REPORT/work (captures and databases) after the run");
  app->add_flag("--validate", o->validation, "Run with the Vulkan validation layer");
  return {app, [o, out, capture] {
            o->out = *out;
            o->capture = *capture;
            const bench::Report report = bench::runReport(*o, [](const std::string& line) {
              std::printf("%s\n", line.c_str());
              std::fflush(stdout);
            });
            const std::vector<std::string> problems = bench::checkReport(o->out);
            for (const std::string& p : problems) std::fprintf(stderr, "report incomplete: %s\n", p.c_str());
            if (!problems.empty())
              throw Failure(runtimeError(o->out.string() + ": the report is incomplete (" + std::to_string(problems.size()) + " problems above)"));
            std::printf("%s/report.md: %zu compression rows, %zu timing rows, %zu error rows, %zu plots, %.1f min\n",
                        o->out.string().c_str(), report.compression.size(), report.timings.size(), report.errors.size(),
                        report.plots.size(), report.seconds / 60);
          }};
}

} // namespace btfx::cli
