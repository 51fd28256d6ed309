#pragma once
// The whole of `btfx acquire` (paper sections 3 and 5.2): capture set -> silhouettes -> geometry (hull,
// optional scan by ICP) -> textures, re-indexed, with alpha -> raw BTF database and its mesh as PLY; with
// the virtual platform's ground truth, the accuracy of each stage.
#include <filesystem>
#include <functional>
#include <optional>

#include "acquire/geometry.h"
#include "acquire/mesh_metrics.h"
#include "acquire/silhouette.h"
#include "acquire/stage_meter.h"
#include "acquire/texture_stage.h"
#include "acquire/truth_metrics.h"

namespace btfx::acquire {

struct AcquireOptions {
  SilhouetteOptions silhouettes;
  GeometryOptions geometry;
  TextureOptions textures;
  std::filesystem::path truth; // DIR-truth/ of a synthetic capture, or empty
  size_t truthPolygons = 16;   // polygons whose textures are recomputed from the true material
  int threads = 0;             // every stage (0: one per core); the database bytes do not depend on it
};

struct TruthReport {
  MeshDistance hull, mesh; // Chamfer against the true mesh (reference)
  TextureTruthError textures;
};

struct AcquireReport {
  std::filesystem::path database, ply;
  size_t images = 0, missingImages = 0;
  GeometryReport geometry;
  TextureReport textures;
  std::optional<TruthReport> truth;
  std::vector<StageMeasure> stages;
  double totalSeconds = 0, peakMiB = 0;
};

// The PLY written beside a database: "<database>.ply".
std::filesystem::path meshPathFor(const std::filesystem::path& database);

// Runs every stage. Input Errors (bad capture, unreadable image, bad truth folder, a scan that does not
// fit) are Failure(Input) naming the file; nothing is left at the outputs on any failure. progress gets
// (stage label, total steps) when a stage with a progress bar starts and is then called once per step.
struct AcquireProgress {
  std::function<void(const std::string& label, uint64_t total)> start;
  std::function<void()> step;
  std::function<void()> finish;
};
AcquireReport runAcquire(const std::filesystem::path& capture, const std::filesystem::path& database,
                         const AcquireOptions& options, const AcquireProgress& progress = {});

// The report as the command prints it.
std::string formatReport(const AcquireReport& report);

} // namespace btfx::acquire
