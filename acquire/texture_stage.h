#pragma once
// The texture stage of `btfx acquire` (paper section 3 and 5.2): from a capture set, the final mesh and the
// silhouettes to the raw BTF database, written polygon-major through compress's DatabaseWriter (atomic:
// nothing at the path unless every polygon was written).
#include <cstddef>
#include <filesystem>
#include <functional>

#include "acquire/alpha.h"
#include "acquire/silhouette.h"
#include "acquire/texture_sampler.h"
#include "capture/format/capture_set.h"
#include "capture/geometry/mesh.h"

namespace btfx::acquire {

struct TextureOptions {
  size_t texelsPerEdge = 16;              // n: Nt = n(n+1)/2 texels per polygon (16: the paper's 136)
  size_t memoryBudgetBytes = size_t(2) << 30; // polygon batch memory; more batches go through a spill file
  int threads = 0;                        // images in parallel (0: one per core); output bytes do not depend on it
  SamplingOptions sampling;
  AlphaOptions alpha;
};

struct TextureReport {
  size_t polygons = 0, textures = 0;      // textures = polygons x grid textures
  size_t present = 0;                     // textures captured
  size_t missingSlot = 0;                 // missing because the slot's image is missing (lamp behind the arc)
  size_t unseen = 0;                      // missing because the polygon is back-facing, hidden or off the silhouette
  size_t partial = 0;                     // of those, (polygon, view)s with some texels seen (rule: missing)
  size_t boundaryTextures = 0;            // present textures with alpha estimated
  size_t batches = 0, imagesDecoded = 0; // batches written; each present image is decoded once
  size_t spillBytes = 0;                  // written to the spill file (0: one batch, no spill)
  size_t databaseBytes = 0;
};

// Writes the database at path. mesh is the final mesh (object frame); silhouettes from computeSilhouettes.
// An unreadable image is Failure(Input) naming it (and nothing is written). progress, if set, is called
// once per image decoded, from the calling thread or a worker.
TextureReport writeTextureDatabase(const capture::CaptureSet& set, const capture::Mesh& mesh,
                                   const Silhouettes& silhouettes, const TextureOptions& options,
                                   const std::filesystem::path& path, const std::function<void()>& progress = {});

// Images the stage decodes (for a progress bar): every present image once.
size_t textureStageImageReads(const capture::CaptureSet& set);

} // namespace btfx::acquire
