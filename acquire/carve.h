#pragma once
// The visual hull by octree voxel carving (Potmesil 1987, Szeliski 1993): a cell whose projection lies
// outside the silhouette in any view is removed, one inside every silhouette is kept whole, and a cell on
// a silhouette's boundary is split in eight, down to the finest level. Projections are tested against each
// silhouette's signed distance transform, so a cell costs one lookup per view and the tests are
// conservative. The hull's surface is the zero set of the largest (over views) signed distance of a
// point's projection to the silhouette's outline, polygonised over the finest boundary cells only by
// marching tetrahedra (a Kuhn split of each cube; the same scheme as capture::polygonize, but sparse
// and over this field): closed, 2-manifold and outward by construction, with sub-voxel vertices.
#include <cstddef>

#include "acquire/silhouette.h"
#include "capture/format/capture_set.h"
#include "capture/geometry/mesh.h"
#include "base/error.h"

namespace btfx::acquire {

struct CarveOptions {
  int resolution = 64;  // finest cells along the hull's bounding cube; rounded up to a power of two in [8, 1024]
  int threads = 0;      // 0: one per core; the result does not depend on it
};

struct CarveReport {
  int resolution = 0;          // the power of two used
  double cellSize = 0;         // finest cell edge, object-frame units
  size_t views = 0;            // views with a silhouette
  size_t cellsTested = 0;      // octree cells classified, all levels
  size_t boundaryCells = 0;    // finest cells on the surface
  double insideVolume = 0;     // volume of the cells found wholly inside
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}; // bounding cube of the fine pass
  double carveSeconds = 0, surfaceSeconds = 0;
};

// Carves the visual hull of the silhouettes (object frame: the rig's turntable turns are undone) and
// returns its surface, undecimated. Input Errors: no view with a silhouette, a camera that does not have
// the turntable axis in front of it, a hull that carves to nothing (the silhouettes do not agree on any
// volume, e.g. wrong calibration).
Result<capture::Mesh> carveVisualHull(const capture::CaptureSet& set, const Silhouettes& silhouettes,
                                      const CarveOptions& options, CarveReport* report = nullptr);

} // namespace btfx::acquire
