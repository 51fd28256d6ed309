// btfx bench compress: the paper's Table 2 on a synthetic BTF (bench/table2_bench.h), printed and as
// CSV; --write-db instead writes the synthetic polygons as a raw database for `btfx compress`.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "base/progress.h"
#include "format/btf_database.h"
#include "bench/table2_bench.h"
#include "cli/command.h"

namespace btfx::cli {
namespace {

// A strip of triangles, one per synthetic polygon, so the database has a mesh to carry.
format::Mesh stripMesh(size_t triangles) {
  format::Mesh mesh;
  for (size_t v = 0; v < triangles + 2; ++v) {
    mesh.positions.push_back(float(v / 2));
    mesh.positions.push_back(float(v % 2));
    mesh.positions.push_back(0.0f);
  }
  for (size_t t = 0; t < triangles; ++t)
    for (size_t k : {t, t + 1 + (t % 2), t + 2 - (t % 2)}) mesh.indices.push_back(uint32_t(k));
  return mesh;
}

} // namespace

Command addBenchCommand(CLI::App& root) {
  struct Options {
    size_t polygons = 100, plainPolygons = 10, threads = 0;
    std::string csv, database;
    uint64_t seed = 2002;
    double alphaFraction = 0;
    std::vector<std::string> methods;
    size_t repeats = 1;
    std::string sourceDb;
    std::string grid = "paper";
  };
  auto o = std::make_shared<Options>();
  CLI::App* bench = root.add_subcommand("bench", "Benchmarks (timings, not tests)");
  bench->require_subcommand(1);
  CLI::App* app = bench->add_subcommand("compress", "The paper's Table 2 (SVD, 3D TPE, 4D TPE) on a synthetic BTF");
  app->add_option("--polygons", o->polygons, "polygons to compress per method (paper: 100)")->check(CLI::Range(1, 100000));
  app->add_option("--plain-polygons", o->plainPolygons, "polygons for the slow unprojected TPE rows");
  app->add_option("--threads", o->threads, "polygons in parallel (0 = all cores)");
  app->add_option("--seed", o->seed, "synthetic data seed");
  app->add_option("--csv", o->csv, "also write the table as CSV here");
  app->add_option("--methods", o->methods, "rows to run (default all): svd svd+dc tpe3 tpe3-plain tpe4 tpe4-plain "
                                         "tpe3-f64 tpe4-f64 tpe3+refine tpe4+refine tpe3+colour tpe3+lumchroma tpe3+weighted tpe4+weighted tucker")
      ->delimiter(',')
      ->check(CLI::IsMember({"svd", "svd+dc", "tpe3", "tpe3-plain", "tpe4", "tpe4-plain", "tpe3-f64", "tpe4-f64",
                             "tpe3+refine", "tpe4+refine", "tpe3+colour", "tpe3+lumchroma", "tpe3+weighted", "tpe4+weighted", "tucker"}));
  app->add_option("--repeats", o->repeats, "runs per row; terms/s/core is the median run's")->check(CLI::Range(1, 100));
  app->add_option("--db", o->sourceDb, "benchmark a raw BTF database (e.g. from btfx acquire) instead of synthetic data");
  app->add_option("--grid", o->grid, "synthetic lattice: paper (136 texels, 12x3 views, 12x6 lights) | small (28 texels, "
                                     "6x2 views, 6x3 lights: quick runs of every row)")
      ->check(CLI::IsMember({"paper", "small"}))
      ->capture_default_str();
  app->add_option("--write-db", o->database, "write the synthetic polygons as a raw database and stop");
  app->add_option("--alpha", o->alphaFraction, "with --write-db: share of polygons with a soft alpha edge (paper 5.2)")
      ->check(CLI::Range(0.0, 1.0));
  return {app, [o] {
            bench::BenchOptions options;
            options.polygons = o->polygons;
            options.plainPolygons = o->plainPolygons;
            options.threads = o->threads;
            options.data.seed = o->seed;
            if (o->grid == "small") options.data.grid = {28, 6, 2, 6, 3};
            options.methods = o->methods;
            options.repeats = o->repeats;
            if (!o->sourceDb.empty()) {
              // Opened here first so that a bad database is an input error before any work.
              const format::DatabaseReader db = format::DatabaseReader::open(o->sourceDb).take();
              options.database = o->sourceDb;
              options.polygons = std::min(options.polygons, db.info().polygonCount());
            }
            if (!o->database.empty()) {
              options.data.alphaFraction = o->alphaFraction;
              format::DatabaseInfo info;
              info.grid = options.data.grid;
              info.channels = uint32_t(options.data.channels);
              info.hasAlpha = o->alphaFraction > 0;
              info.viewElevationStartDeg = float(bench::kSyntheticViewElevationStartDeg);
              info.lightElevationStartDeg = float(bench::kSyntheticLightElevationStartDeg);
              info.mesh = stripMesh(o->polygons);
              format::DatabaseWriter writer(o->database, info);
              for (size_t i = 0; i < o->polygons; ++i) writer.write(bench::syntheticPolygon(options.data, i));
              writer.commit();
              std::printf("%s: %zu synthetic polygons\n", o->database.c_str(), o->polygons);
              return;
            }
            std::vector<bench::BenchRow> rows;
            {
              Progress progress("table 2", bench::table2Steps(options));
              rows = bench::runTable2(options, [&](size_t, size_t) { progress.advance(); });
            }
            std::fputs(bench::formatTable2(rows).c_str(), stdout);
            for (const std::string& line : bench::table2SkippedRows(options)) std::printf("%s\n", line.c_str());
            if (!o->csv.empty()) {
              const std::string csv = bench::formatTable2Csv(rows);
              writeTextAtomic(o->csv, csv);
            }
          }};
}

} // namespace btfx::cli
