// btfx acquire CAPTURE -o DB: paper sections 3 and 5.2, from a capture set (capture/FORMAT.md) to a raw
// BTF database (format/FORMATS.md) and its mesh as DB.ply (acquire/acquire.h).
#include <cstdio>
#include <memory>

#include "acquire/acquire.h"
#include "base/progress.h"
#include "cli/command.h"

namespace btfx::cli {

Command addAcquireCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "acquire", "Acquire a raw BTF database from a capture set: silhouettes, visual hull (or an aligned scan), "
                 "texel lattices sampled from every image, re-indexed, with alpha at the contour (paper 3, 5.2)");
  auto o = std::make_shared<acquire::AcquireOptions>();
  auto capture = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto scan = std::make_shared<std::string>();
  auto truth = std::make_shared<std::string>();
  auto memoryMiB = std::make_shared<size_t>(2048);
  auto noAlpha = std::make_shared<bool>(false);
  auto noScan = std::make_shared<bool>(false);
  app->add_option("capture", *capture, "capture set folder (capture/FORMAT.md)")->required();
  app->add_option("-o,--output", *output, "raw BTF database to write (format/FORMATS.md); the mesh goes to DB.ply")
      ->required();
  app->add_option("--truth", *truth, "ground-truth folder of a synthetic capture (DIR-truth): print the accuracy");
  app->add_option("--polygons", o->geometry.targetPolygons, "polygons of the final mesh (the paper's 5000)")
      ->check(CLI::Range(4, 1000000))
      ->capture_default_str();
  app->add_option("--texels-per-edge", o->textures.texelsPerEdge,
                  "texels along a polygon's edge, n(n+1)/2 per polygon (16: the paper's 136)")
      ->check(CLI::Range(1, 361))
      ->capture_default_str();
  app->add_option("--hull-resolution", o->geometry.hullResolution, "finest octree cells along the hull's bounding cube")
      ->check(CLI::Range(8, 1024))
      ->capture_default_str();
  app->add_option("--scan", *scan, "range scan to align and use as the geometry (default: the capture's scan.ply)");
  app->add_flag("--no-scan", *noScan, "use the visual hull even if the capture has a scan");
  app->add_flag("--no-alpha", *noAlpha, "do not estimate alpha at the contour");
  app->add_option("--memory-mb", *memoryMiB, "memory for a batch of polygons' textures; with more than one batch, every image is sampled once into a spill file beside the output (about the database's size) and read back batch by batch")
      ->check(CLI::Range(16, 1 << 20))
      ->capture_default_str();
  app->add_option("--truth-polygons", o->truthPolygons, "polygons whose textures --truth recomputes from the material")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app->add_option("--threads", o->threads, "worker threads (0: one per core); the output does not depend on it")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  return {app, [=] {
            o->geometry.scan = *scan;
            o->geometry.useScan = !*noScan;
            o->textures.alpha.enabled = !*noAlpha;
            o->textures.memoryBudgetBytes = *memoryMiB << 20;
            o->truth = *truth;
            std::unique_ptr<Progress> bar;
            acquire::AcquireProgress progress;
            progress.start = [&bar](const std::string& label, uint64_t total) { bar = std::make_unique<Progress>(label, total); };
            progress.step = [&bar] { bar->advance(); };
            progress.finish = [&bar] { bar.reset(); };
            const acquire::AcquireReport report = acquire::runAcquire(*capture, *output, *o, progress);
            std::fputs(acquire::formatReport(report).c_str(), stdout);
          }};
}

} // namespace btfx::cli
