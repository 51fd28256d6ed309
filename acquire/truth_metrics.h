#pragma once
// Texture accuracy against the virtual platform's ground truth (`btfx acquire --truth DIR`): for probe
// polygons of a written database, each present texture is recomputed directly from the true material at
// the same texel points and conditions (the camera ray through the texel onto the true mesh, the slot's
// lamp with the true shadows, the platform's lighting, 8-bit sRGB without noise) and compared in codes.
#include <cstddef>
#include <filesystem>

#include "capture/format/capture_set.h"
#include "base/error.h"

namespace btfx::acquire {

struct TextureTruthError {
  size_t probePolygons = 0, comparedTextures = 0;
  double rmsCodes = 0;          // RMS over every channel and texel of the compared (present) textures
  double meanAbsCodes = 0;
  double opaqueRmsCodes = 0;    // the same over texels with alpha 1 (not in the contour's mixed band)
  double opaqueFraction = 0;    // their share of the compared samples
  double missingFraction = 0;   // over all textures of all polygons of the database
  double unseenFraction = 0;    // the missing ones whose image exists (hidden, back-facing, partial)
};

// probePolygons evenly spaced polygons are compared (all if the database has fewer). truthDir is
// DIR-truth/ (truth.json, mesh.ply, material.json); a missing or malformed file is an input Error naming it.
Result<TextureTruthError> textureErrorAgainstTruth(const std::filesystem::path& database,
                                                   const capture::CaptureSet& set,
                                                   const std::filesystem::path& truthDir, size_t probePolygons,
                                                   int threads);

} // namespace btfx::acquire
