// Visual hull carving against analytic objects: a sphere's hull from the default rig's 36 views is the
// sphere within the polygonal bound that 12 azimuths allow; a cube's hull from nearly orthographic views
// (every face seen edge-on by some camera) is the cube; under perspective the carved surface lies on the
// exact visual hull (points projecting onto the silhouettes' outlines). Decimated hulls are closed,
// manifold and outward.
#include <doctest/doctest.h>

#include "acquire/carve.h"
#include "acquire/closest_point.h"
#include "acquire/mesh_metrics.h"
#include "analytic_scene.h"
#include "capture/geometry/polygonize.h"

#include <opencv2/imgproc.hpp>

using namespace btfx;
using namespace btfx::acquire;
using namespace btfx::acquire::test;

namespace {

Eigen::Vector3d toEigen(capture::Vec3 v) { return {v.x, v.y, v.z}; }

capture::Mesh carve(const capture::Rig& rig, const HitTest& hit, int resolution, CarveReport& report) {
  const capture::CaptureSet set = inMemorySet(rig);
  CarveOptions options;
  options.resolution = resolution;
  Result<capture::Mesh> mesh = carveVisualHull(set, analyticSilhouettes(rig, hit), options, &report);
  REQUIRE_MESSAGE(mesh.ok(), (mesh.ok() ? "" : mesh.error().describe()));
  return mesh.value();
}

} // namespace

TEST_CASE("carving a sphere from the default rig's views gives the sphere") {
  const double r = 0.8;
  CarveReport report;
  const capture::Mesh hull = carve(arcRig(128, 4.0), sphere(r), 32, report);
  CHECK(report.resolution == 32);
  CHECK(report.boundaryCells > 500);
  CHECK(report.insideVolume > 0.3 * 4.0 / 3.0 * M_PI * r * r * r); // the octree kept big inside cells whole

  SUBCASE("the surface is closed, manifold and outward, before and after decimation") {
    CHECK(checkTopology(hull).ok());
    const capture::Mesh small = capture::decimate(hull, 2000);
    CHECK(small.triangles.size() <= 2000);
    const MeshTopology t = checkTopology(small);
    CHECK(t.closed());
    CHECK(t.manifold());
    CHECK(t.orientedOutward());
  }
  SUBCASE("the hull encloses the sphere and stays within the 12-azimuth bound") {
    // A visual hull contains the object: no vertex inside the sphere by more than the silhouettes'
    // pixel quantisation (half a pixel is 0.008 to 0.012 units here, at depths 3.2 to 4.8). 12 views 30 degrees apart bound it by a 12-gon whose
    // corners stand 1/cos(15 deg) - 1 = 3.5% out; perspective cones are tighter than that.
    double lo = 1e9, hi = 0;
    for (const capture::Vec3& p : hull.positions) {
      lo = std::min(lo, double(capture::length(p)));
      hi = std::max(hi, double(capture::length(p)));
    }
    CHECK(lo > r - 0.012);
    CHECK(hi < r * 1.036);
    // Chamfer distance to the exact sphere: hull samples by |p| - r, sphere samples (uniform directions)
    // by their nearest point on the hull.
    double toSphere = 0, toHull = 0;
    const std::vector<Eigen::Vector3d> onHull = sampleSurface(hull, 4000, 3);
    for (const Eigen::Vector3d& p : onHull) toSphere += std::abs(p.norm() - r) / double(onHull.size());
    const ClosestPoint nearest(hull);
    const int n = 4000;
    for (int i = 0; i < n; ++i) { // a Fibonacci spiral: even directions
      const double y = 1 - 2 * (i + 0.5) / n, ring = std::sqrt(1 - y * y), phi = i * M_PI * (3 - std::sqrt(5.0));
      toHull += nearest.nearest(r * Eigen::Vector3d(ring * std::cos(phi), y, ring * std::sin(phi))).distance / n;
    }
    const double percent = 100 * 0.5 * (toSphere + toHull) / r;
    MESSAGE("sphere hull: Chamfer " << percent << "% of the radius");
    CHECK(percent < 1.0);
  }
}

TEST_CASE("carving a cube from nearly orthographic views gives the cube") {
  const double h = 0.5;
  CarveReport report;
  // Cameras 60 units away (focal scaled to the same framing): every face of the axis-aligned cube is seen
  // edge-on by the cameras at elevation 0 and azimuths 0, 90, 180, 270 to within 0.5 degree.
  const capture::Mesh hull = carve(arcRig(128, 60.0), box(h), 64, report);
  CHECK(checkTopology(hull).ok());
  const MeshDistance d = chamferDistance(hull, cubeMesh(h), 3000, 5);
  MESSAGE("cube hull: Chamfer " << d.percent() << "% of the radius, Hausdorff " << d.hausdorff << ", cell " << report.cellSize);
  // Tolerance: the perspective wedges left beyond each face (h * d / (d - h) - h = 0.004), the
  // half-pixel outline (0.003) and marching tetrahedra's cut corners and edges (within a cell, 0.018).
  CHECK(d.percent() < 0.5);
  CHECK(d.hausdorff < 1.5 * report.cellSize);
}

TEST_CASE("under perspective the carved surface lies on the exact visual hull") {
  // The cube's hull from 4 units away is not the cube (roof-shaped wedges beyond each face, where no
  // camera sees the face edge-on), but its vertices must project onto the silhouettes: inside every
  // analytic silhouette and on the outline of at least one, to within a pixel.
  const capture::Rig rig = arcRig(96, 4.0);
  CarveReport report;
  const capture::Mesh hull = carve(rig, box(0.5), 32, report);
  const HitTest cube = box(0.5);
  int outside = 0, offOutline = 0;
  for (size_t i = 0; i < hull.positions.size(); i += 31) {
    const Eigen::Vector3d p = toEigen(hull.positions[i]);
    double nearestOutline = 1e9;
    bool inAll = true;
    for (int a = 0; a < rig.turntableCount; ++a)
      for (int b = 0; b < 3; ++b) {
        const capture::RigCamera& cam = rig.cameras[size_t(b)];
        const Eigen::Matrix3d turn = capture::rotationY(a * rig.turntableStepDeg);
        const Eigen::Vector3d q = cam.K * (cam.worldToCamera.topLeftCorner<3, 3>() * (turn * p) + cam.worldToCamera.topRightCorner<3, 1>());
        const double u = q.x() / q.z(), v = q.y() / q.z();
        // Distance in pixels to the analytic outline: search a ring of rays around (u, v).
        auto hits = [&](double x, double y) {
          Eigen::Vector3d o, dir, n;
          double t;
          pixelRay(rig, a, b, x, y, o, dir);
          return cube(o, dir, t, n);
        };
        const bool in = hits(u, v);
        double outline = 1e9;
        for (double radius : {0.25, 0.5, 1.0, 1.5})
          for (int k = 0; k < 16 && outline > radius; ++k)
            if (hits(u + radius * std::cos(k * M_PI / 8), v + radius * std::sin(k * M_PI / 8)) != in) outline = radius;
        if (!in && outline > 1.0) inAll = false;
        nearestOutline = std::min(nearestOutline, outline);
      }
    outside += !inAll;
    offOutline += nearestOutline > 1.0;
  }
  CHECK(outside == 0);
  CHECK(offOutline == 0);
  const MeshDistance d = chamferDistance(hull, cubeMesh(0.5), 3000, 5);
  MESSAGE("perspective cube hull: Chamfer " << d.percent() << "% of the radius (the wedges)");
  CHECK(d.percent() < 4.0);
}

TEST_CASE("degenerate silhouettes are input errors, not crashes") {
  const capture::Rig rig = arcRig(64, 4.0, 4);
  const capture::CaptureSet set = inMemorySet(rig);
  Silhouettes s = analyticSilhouettes(rig, sphere(0.6));

  SUBCASE("an empty silhouette") {
    s.masks[3].setTo(0);
    const Result<capture::Mesh> r = carveVisualHull(set, s, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().kind == ErrorKind::Input);
    CHECK(r.error().describe().find("a01_b00") != std::string::npos);
    CHECK(r.error().describe().find("empty") != std::string::npos);
  }
  SUBCASE("silhouettes that agree on no volume") {
    // A blob in the top-left corner of camera 0 before and after half a turn: the two bundles of rays
    // run on opposite sides of the object's x = 0 plane and never meet.
    for (int a : {0, 2}) {
      s.masks[size_t(a * 3)].setTo(0);
      cv::circle(s.masks[size_t(a * 3)], cv::Point(3, 3), 2, cv::Scalar(255), -1);
    }
    const Result<capture::Mesh> r = carveVisualHull(set, s, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().kind == ErrorKind::Input);
    CHECK(r.error().describe().find("visual hull") != std::string::npos);
  }
  SUBCASE("silhouettes covering every image") {
    for (cv::Mat1b& m : s.masks) m.setTo(255);
    const Result<capture::Mesh> r = carveVisualHull(set, s, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().describe().find("do not bound") != std::string::npos);
  }
  SUBCASE("no view with images") {
    for (cv::Mat1b& m : s.masks) m = cv::Mat1b();
    const Result<capture::Mesh> r = carveVisualHull(set, s, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().describe().find("no view") != std::string::npos);
  }
  SUBCASE("silhouettes of another rig") {
    s.masks.pop_back();
    const Result<capture::Mesh> r = carveVisualHull(set, s, {});
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().kind == ErrorKind::Input);
  }
}

TEST_CASE("carving does not depend on the thread count") {
  const capture::Rig rig = arcRig(64, 4.0, 6);
  const capture::CaptureSet set = inMemorySet(rig);
  const Silhouettes s = analyticSilhouettes(rig, sphereWithRod(0.6, 0.05, 1.0));
  CarveOptions one, three;
  one.resolution = three.resolution = 32;
  one.threads = 1;
  three.threads = 3;
  const capture::Mesh a = carveVisualHull(set, s, one).take(), b = carveVisualHull(set, s, three).take();
  REQUIRE(a.triangles.size() == b.triangles.size());
  CHECK(a.triangles == b.triangles);
  bool same = a.positions.size() == b.positions.size();
  for (size_t i = 0; same && i < a.positions.size(); ++i)
    same = a.positions[i].x == b.positions[i].x && a.positions[i].y == b.positions[i].y && a.positions[i].z == b.positions[i].z;
  CHECK(same);
}
