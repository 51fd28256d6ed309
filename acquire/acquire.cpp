#include "acquire/acquire.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "acquire/mesh_io.h"
#include "base/atomic_file.h"

namespace btfx::acquire {

std::filesystem::path meshPathFor(const std::filesystem::path& database) {
  std::filesystem::path p = database;
  p += ".ply";
  return p;
}

AcquireReport runAcquire(const std::filesystem::path& capturePath, const std::filesystem::path& database,
                         const AcquireOptions& options, const AcquireProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  AcquireReport report;
  report.database = database;
  report.ply = meshPathFor(database);
  StageMeter meter;

  meter.begin("read capture");
  const capture::CaptureSet set = capture::readCaptureSet(capturePath).take();
  for (const std::string& warning : set.warnings) std::fprintf(stderr, "btfx: warning: %s\n", warning.c_str());
  report.missingImages = set.rig.missing.size();
  report.images = set.rig.slotCount() - report.missingImages;
  // The truth's mesh is read first so that a bad --truth folder fails before the long stages.
  std::optional<capture::Mesh> trueMesh;
  if (!options.truth.empty()) {
    trueMesh = readMesh(options.truth / "mesh.ply").take();
    for (const char* name : {"truth.json", "material.json"})
      if (!std::filesystem::is_regular_file(options.truth / name))
        throw Failure(inputError((options.truth / name).string(), "", "no such file (--truth must be a DIR-truth folder)"));
  }
  meter.end();

  // A killed run's temporaries of these outputs go now, not only when this run reaches them.
  removeStaleTemporaries(database);
  removeStaleTemporaries(report.ply);
  meter.begin("silhouettes");
  SilhouetteOptions silhouetteOptions = options.silhouettes;
  silhouetteOptions.threads = options.threads;
  const Silhouettes silhouettes = computeSilhouettes(set, silhouetteOptions).take();
  meter.end();

  meter.begin("geometry");
  GeometryOptions geometryOptions = options.geometry;
  geometryOptions.threads = options.threads;
  geometryOptions.icp.threads = options.threads;
  Geometry geometry = acquireGeometry(set, silhouettes, geometryOptions).take();
  report.geometry = geometry.report;
  meter.end();

  meter.begin("textures + database");
  {
    // The PLY's temporary is written first and renamed only once the database is committed, so that a
    // failure leaves neither.
    AtomicFile ply(report.ply);
    const std::vector<std::byte> plyBytes = capture::plyBytes(geometry.mesh);
    ply.write(plyBytes);
    TextureOptions textureOptions = options.textures;
    textureOptions.threads = options.threads;
    if (progress.start) progress.start("textures", textureStageImageReads(set));
    report.textures = writeTextureDatabase(set, geometry.mesh, silhouettes, textureOptions, database, progress.step);
    if (progress.finish) progress.finish();
    ply.commit();
  }
  meter.end();

  if (trueMesh) {
    meter.begin("truth metrics");
    TruthReport truth;
    truth.hull = chamferDistance(geometry.hull, *trueMesh);
    truth.mesh = chamferDistance(geometry.mesh, *trueMesh);
    truth.textures =
        textureErrorAgainstTruth(database, set, options.truth, options.truthPolygons, options.threads).take();
    report.truth = truth;
    meter.end();
  }
  report.stages = meter.stages();
  report.totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // The per-stage reset of the high-water mark resets getrusage's too: the run's peak is the stages' largest.
  for (const StageMeasure& s : report.stages) report.peakMiB = std::max(report.peakMiB, s.peakMiB);
  return report;
}

namespace {

std::string line(const char* format, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

} // namespace

std::string formatReport(const AcquireReport& r) {
  std::ostringstream out;
  const GeometryReport& g = r.geometry;
  const TextureReport& t = r.textures;
  out << line("%s: %zu polygons, %zu textures each, from %zu images (%zu slots missing)\n", r.database.c_str(),
              t.polygons, t.polygons ? t.textures / t.polygons : size_t(0), r.images, r.missingImages);
  out << line("  mesh: %s (hull %zu triangles%s)\n", r.ply.c_str(), g.hullTriangles,
              g.scanUsed ? (", scan " + g.scanPath + line(" aligned, residual %.4f", g.icp.rmsInliers)).c_str() : "");
  out << line("  textures: %.1f%% present, %.1f%% missing slots, %.1f%% not seen (back-facing, hidden, off the "
              "silhouette; %zu partly seen polygon views counted missing); %zu with alpha; %zu batches, %zu images "
              "decoded%s; %.1f MiB\n",
              100.0 * double(t.present) / double(t.textures), 100.0 * double(t.missingSlot) / double(t.textures),
              100.0 * double(t.unseen) / double(t.textures), t.partial, t.boundaryTextures, t.batches,
              t.imagesDecoded,
              t.spillBytes ? line(" (spill %.1f MiB)", double(t.spillBytes) / (1024.0 * 1024.0)).c_str() : "",
              double(t.databaseBytes) / (1024.0 * 1024.0));
  if (r.truth) {
    const TruthReport& tr = *r.truth;
    out << line("  truth: hull Chamfer %.3f%% of the bounding radius, final mesh %.3f%%\n", tr.hull.percent(),
                tr.mesh.percent());
    out << line("  truth: texture RMS %.2f codes (mean |e| %.2f) over %zu textures of %zu polygons; opaque "
                "texels %.2f (%.0f%% of samples); %.1f%% of all textures missing (%.1f%% not seen)\n",
                tr.textures.rmsCodes, tr.textures.meanAbsCodes, tr.textures.comparedTextures,
                tr.textures.probePolygons, tr.textures.opaqueRmsCodes, 100.0 * tr.textures.opaqueFraction,
                100.0 * tr.textures.missingFraction, 100.0 * tr.textures.unseenFraction);
  }
  out << "  stage                  seconds  CPU seconds   peak MiB\n";
  for (const StageMeasure& s : r.stages)
    out << line("  %-22s %8.1f %12.1f %10.0f%s\n", s.name.c_str(), s.seconds, s.cpuSeconds, s.peakMiB,
                s.peakExact ? "" : " (process)");
  out << line("  geometry: carve %.1f s, surface %.1f s, decimate %.1f s, scan %.1f s, ICP %.1f s\n", g.carveSeconds,
              g.surfaceSeconds, g.decimateSeconds, g.scanSeconds, g.icpSeconds);
  out << line("  total %.1f s, peak %.0f MiB\n", r.totalSeconds, r.peakMiB);
  return out.str();
}

} // namespace btfx::acquire
