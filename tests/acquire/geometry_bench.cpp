// Geometry benchmark (not a test; timings never decide pass or fail): silhouettes, carving, surface,
// decimation and ICP on a capture set, with Chamfer distances to the true mesh when DIR-truth exists.
// Usage: btfx_geometry_bench CAPTURE [resolution[,resolution...]] [target polygons] [scan|noscan|both] [threads]
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "acquire/geometry.h"
#include "acquire/mesh_io.h"
#include "capture/synth/synth.h"

using namespace btfx;
using namespace btfx::acquire;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CAPTURE [resolution=128] [target=5000] [scan|noscan|both] [threads=0]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  GeometryOptions options;
  std::vector<int> resolutions{options.hullResolution};
  if (argc > 2) {
    resolutions.clear();
    for (std::string list = argv[2]; !list.empty();) {
      const size_t comma = list.find(',');
      resolutions.push_back(std::atoi(list.substr(0, comma).c_str()));
      list = comma == std::string::npos ? "" : list.substr(comma + 1);
    }
  }
  if (argc > 3) options.targetPolygons = std::atoi(argv[3]);
  std::vector<bool> scanModes{true};
  if (argc > 4) scanModes = std::string(argv[4]) == "both" ? std::vector<bool>{false, true}
                                                           : std::vector<bool>{std::string(argv[4]) != "noscan"};
  if (argc > 5) options.threads = std::atoi(argv[5]);
  try {
    const capture::CaptureSet set = capture::readCaptureSet(dir).take();
    SilhouetteOptions so;
    so.threads = options.threads;
    SilhouetteReport sr;
    const std::clock_t cpu0 = std::clock();
    const Silhouettes s = computeSilhouettes(set, so, &sr).take();
    // Process CPU time (all threads): on a shared machine, wall time says more about the neighbours.
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    double sigma = 0, fraction = 0;
    for (size_t i = 0; i < sr.noiseSigma.size(); ++i) {
      sigma += sr.noiseSigma[i] / double(sr.noiseSigma.size());
      fraction += sr.objectFraction[i] / double(sr.noiseSigma.size());
    }
    std::printf("silhouettes  %7.2f s  (CPU %.2f s; %zu views, mean noise %.2f codes, object %.1f%% of pixels)\n", sr.seconds,
                cpu, sr.noiseSigma.size(), sigma * 255, 100 * fraction);
    for (int resolution : resolutions)
    for (bool scan : scanModes) {
    options.hullResolution = resolution;
    options.useScan = scan;
    const Geometry g = acquireGeometry(set, s, options).take();
    const GeometryReport& r = g.report;
    std::printf("carving      %7.2f s  (resolution %d, cell %.4f, %zu cells tested, %zu on the surface)\n", r.carveSeconds,
                r.carve.resolution, r.carve.cellSize, r.carve.cellsTested, r.carve.boundaryCells);
    std::printf("surface      %7.2f s  (%zu triangles)\n", r.surfaceSeconds, r.hullSurfaceTriangles);
    std::printf("decimation   %7.2f s  (%zu triangles, closed %d manifold %d outward %d)\n", r.decimateSeconds,
                r.hullTriangles, r.hullTopology.closed(), r.hullTopology.manifold(), r.hullTopology.orientedOutward());
    if (r.scanUsed)
      std::printf("ICP          %7.2f s  (scan %zu triangles; inliers %.3f, RMS %.5f, %d iterations, converged %d); scan decimation %.2f s\n",
                  r.icpSeconds, r.scanTriangles, r.icp.inlierFraction, r.icp.rmsInliers, r.icp.iterations, r.icp.converged,
                  r.scanSeconds);
    const double geometry = r.carveSeconds + r.surfaceSeconds + r.decimateSeconds + r.icpSeconds + r.scanSeconds;
    std::printf("total        %7.2f s  (silhouettes + geometry %.2f s)\n", sr.seconds + geometry, geometry);
    const std::filesystem::path truthDir = capture::truthFolderFor(dir);
    if (std::filesystem::exists(truthDir / "mesh.ply")) {
      const capture::Mesh truth = readMesh(truthDir / "mesh.ply").take();
      const MeshDistance h = chamferDistance(g.hull, truth, 50000, 1), m = chamferDistance(g.mesh, truth, 50000, 1);
      std::printf("Chamfer vs truth: hull %.3f%% of radius %.3f (Hausdorff %.4f); final %.3f%% (Hausdorff %.4f)\n", h.percent(),
                  h.radius, h.hausdorff, m.percent(), m.hausdorff);
    }
    }
  } catch (const Failure& f) {
    std::fprintf(stderr, "%s\n", f.what());
    return f.error().exitCode();
  }
  return 0;
}
