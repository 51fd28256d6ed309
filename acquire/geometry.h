#pragma once
// The geometry half of acquisition (paper section 3): the visual hull carved from the silhouettes,
// decimated to the paper's polygon budget; with a range scan, the scan registered onto the hull by robust
// ICP becomes the geometry (it has the concavities a hull cannot). One call for `btfx acquire`.
#include <filesystem>
#include <string>

#include "acquire/carve.h"
#include "acquire/icp.h"
#include "acquire/mesh_metrics.h"
#include "acquire/silhouette.h"
#include "capture/format/capture_set.h"
#include "capture/geometry/mesh.h"
#include "base/error.h"

namespace btfx::acquire {

struct GeometryOptions {
  int hullResolution = 64;     // finest octree cells along the hull's bounding cube (power of two); the
                               // sub-voxel surface makes the hull view-limited, not grid-limited, from about 32 up
  int targetPolygons = 5000;   // the paper's
  std::filesystem::path scan;  // a scan to use instead of the capture set's scan.ply (empty: that one, if any)
  bool useScan = true;         // false: the hull is the geometry even when a scan exists
  IcpOptions icp;
  int threads = 0;             // 0: one per core; results do not depend on it
};

struct GeometryReport {
  CarveReport carve;
  double carveSeconds = 0, surfaceSeconds = 0, decimateSeconds = 0, scanSeconds = 0, icpSeconds = 0;
  size_t hullSurfaceTriangles = 0; // marching tetrahedra output, before decimation
  size_t hullTriangles = 0;        // decimated hull
  size_t finalTriangles = 0;       // the geometry
  MeshTopology hullTopology, finalTopology;
  bool scanUsed = false;
  std::string scanPath;
  size_t scanTriangles = 0;
  IcpResult icp;                   // transform: scan frame to object frame
};

struct Geometry {
  capture::Mesh hull; // decimated visual hull, object frame; closed, manifold, outward
  capture::Mesh mesh; // the geometry: the hull, or the registered scan (decimated), object frame
  GeometryReport report;
};

// Input Errors: silhouettes that carve nothing (carveVisualHull), an unreadable scan or one with no faces
// (readMesh), a scan that does not fit the hull (fewer than a quarter of its points within the ICP's inlier
// band). Runtime Error: the decimated hull failing its closed/manifold/oriented check (a bug, never
// silently passed on).
Result<Geometry> acquireGeometry(const capture::CaptureSet& set, const Silhouettes& silhouettes,
                                 const GeometryOptions& options);

} // namespace btfx::acquire
