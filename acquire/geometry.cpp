#include "acquire/geometry.h"

#include <chrono>
#include <optional>

#include "acquire/mesh_io.h"
#include "capture/geometry/polygonize.h"

namespace btfx::acquire {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Below this share of scan points near the hull the registration is not trusted: a scan of another
// object, or of a different scale.
constexpr double kMinInlierFraction = 0.25;

capture::Mesh decimateTo(const capture::Mesh& mesh, int target) {
  return int(mesh.triangles.size()) > target ? capture::decimate(mesh, target) : mesh;
}

} // namespace

Result<Geometry> acquireGeometry(const capture::CaptureSet& set, const Silhouettes& silhouettes,
                                 const GeometryOptions& options) {
  if (options.targetPolygons < 4)
    return inputError("", "target polygons", "a closed mesh needs at least 4 triangles, got " +
                                                 std::to_string(options.targetPolygons));
  Geometry out;
  GeometryReport& rep = out.report;
  // A bad scan fails before any carving is done.
  const std::filesystem::path scanPath = !options.scan.empty() ? options.scan : set.scan;
  std::optional<Result<capture::Mesh>> scan;
  if (options.useScan && !scanPath.empty()) {
    scan = readMesh(scanPath);
    if (!*scan) return scan->error();
  }
  CarveOptions carve;
  carve.resolution = options.hullResolution;
  carve.threads = options.threads;
  Result<capture::Mesh> surface = carveVisualHull(set, silhouettes, carve, &rep.carve);
  if (!surface) return surface.error();
  rep.carveSeconds = rep.carve.carveSeconds;
  rep.surfaceSeconds = rep.carve.surfaceSeconds;
  rep.hullSurfaceTriangles = surface.value().triangles.size();

  auto start = Clock::now();
  out.hull = decimateTo(surface.value(), options.targetPolygons);
  rep.decimateSeconds = since(start);
  rep.hullTriangles = out.hull.triangles.size();
  rep.hullTopology = checkTopology(out.hull);
  if (!rep.hullTopology.ok())
    return runtimeError("the decimated visual hull is not a closed, manifold, outward mesh (" +
                        std::to_string(rep.hullTopology.boundaryEdges) + " boundary edges, " +
                        std::to_string(rep.hullTopology.nonManifoldEdges + rep.hullTopology.nonManifoldVertices) +
                        " non-manifold elements, " + std::to_string(rep.hullTopology.inconsistentEdges) +
                        " flipped edges)");
  out.mesh = out.hull;

  if (scan) {
    start = Clock::now();
    rep.scanUsed = true;
    rep.scanPath = scanPath.string();
    rep.scanTriangles = scan->value().triangles.size();
    const std::vector<Eigen::Vector3d> points = sampleSurface(scan->value(), options.icp.samples, options.icp.seed);
    if (points.size() < 6) return inputError(scanPath.string(), "face", "the scan's faces have no area");
    capture::Vec3 centre;
    float scanRadius = 0, hullRadius = 0;
    capture::boundingSphere(scan->value(), centre, scanRadius);
    capture::boundingSphere(surface.value(), centre, hullRadius);
    // ICP is rigid: a scan in other units (millimetres) or of a part cannot be fitted, say so plainly.
    if (!(scanRadius > 0.5f * hullRadius && scanRadius < 2.0f * hullRadius))
      return inputError(scanPath.string(), "", "the scan does not fit the visual hull: its bounding radius " +
                                                   std::to_string(scanRadius) + " is not within a factor 2 of the hull's " +
                                                   std::to_string(hullRadius) + " (another object, or other units?)");
    IcpOptions icp = options.icp;
    icp.threads = options.threads;
    rep.icp = alignPointsToMesh(points, surface.value(), icp);
    rep.icpSeconds = since(start);
    if (rep.icp.inlierFraction < kMinInlierFraction)
      return inputError(scanPath.string(), "", "the scan does not fit the visual hull: only " +
                                                   std::to_string(int(100 * rep.icp.inlierFraction)) +
                                                   "% of its points lie near it after alignment (another object, or another scale?)");
    start = Clock::now();
    out.mesh = decimateTo(transformed(scan->value(), rep.icp.transform), options.targetPolygons);
    rep.scanSeconds = since(start);
  }
  rep.finalTriangles = out.mesh.triangles.size();
  rep.finalTopology = checkTopology(out.mesh);
  return out;
}

} // namespace btfx::acquire
