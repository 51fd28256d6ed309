// acquireGeometry end to end on small synthetic captures (the platform's post box on the small rig): the
// hull is closed, manifold, outward and near the true mesh; with the scan, ICP recovers the scan's true
// pose (truth.json's scan_to_object) and the final mesh is nearer the truth than the hull; bad scans are
// input errors naming the file.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "acquire/geometry.h"
#include "acquire/mesh_io.h"
#include "capture/synth/synth.h"
#include "base/json.h"

using namespace btfx;
using namespace btfx::acquire;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  fs::path dir;
  capture::CaptureSet set;
  Silhouettes silhouettes;
};

Fixture makeFixture(const std::string& object) {
  Fixture f;
  // Per process: CTest runs test cases as separate processes, several at once, and two of them use the
  // post box; a shared folder would be deleted and rewritten under the other's feet.
  f.dir = fs::path(BTFX_TEST_OUTPUT_DIR) / "acquire" / ("geometry_" + object + "_" + std::to_string(::getpid()));
  fs::remove_all(f.dir);
  fs::remove_all(capture::truthFolderFor(f.dir));
  fs::create_directories(f.dir.parent_path());
  capture::SynthOptions o;
  o.object = object;
  o.output = f.dir;
  o.width = o.height = 96;
  o.rig = "small";
  o.triangles = 4000;
  o.scan = true;
  o.latticeViews = o.novelViews = 0;
  capture::runSynth(o);
  f.set = capture::readCaptureSet(f.dir).take();
  f.silhouettes = computeSilhouettes(f.set, {}).take();
  return f;
}

const Fixture& postbox() {
  static const Fixture fixture = makeFixture("postbox");
  return fixture;
}

const Fixture& bear() {
  static const Fixture fixture = makeFixture("bear");
  return fixture;
}

Eigen::Matrix4d matrixFrom(const nlohmann::json& j) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = j.at(size_t(r * 4 + c)).get<double>();
  return m;
}

} // namespace

TEST_CASE("geometry of the small-rig post box, with and without its scan") {
  const Fixture& f = postbox();
  const capture::Mesh truth = readMesh(capture::truthFolderFor(f.dir) / "mesh.ply").take();
  GeometryOptions options;
  options.hullResolution = 32;
  options.targetPolygons = 1500;
  options.icp.samples = 3000;

  SUBCASE("the hull alone") {
    options.useScan = false;
    const Geometry g = acquireGeometry(f.set, f.silhouettes, options).take();
    CHECK_FALSE(g.report.scanUsed);
    CHECK(g.report.hullTriangles <= 1500);
    CHECK(g.report.hullSurfaceTriangles > g.report.hullTriangles);
    CHECK(g.report.hullTopology.ok());
    CHECK(g.mesh.triangles.size() == g.hull.triangles.size());
    // Eight views (4 turns x 2 cameras) bound the post box loosely: a hull a few per cent out.
    const MeshDistance d = chamferDistance(g.hull, truth, 4000, 1);
    MESSAGE("small-rig post box hull: Chamfer " << d.percent() << "% of the radius");
    CHECK(d.percent() < 6.0);
  }
  SUBCASE("the scan registered onto the hull") {
    // The post box is a body of revolution but for its recessed letter slot, which no silhouette shows:
    // the hull fixes the scan's axis and position, not its turn about the axis.
    const Geometry g = acquireGeometry(f.set, f.silhouettes, options).take();
    REQUIRE(g.report.scanUsed);
    const Eigen::Matrix4d want = matrixFrom(readJsonFile(capture::truthFolderFor(f.dir) / "truth.json").at("scan_to_object"));
    const Eigen::Matrix4d got = g.report.icp.transform;
    const Eigen::Vector3d upWant = want.topLeftCorner<3, 3>().transpose() * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d upGot = got.topLeftCorner<3, 3>().transpose() * Eigen::Vector3d::UnitY();
    const double axisError = std::acos(std::clamp(upWant.dot(upGot), -1.0, 1.0)) * 180 / M_PI;
    // The object frame's origin lies on the axis, which any turn about the axis leaves in place.
    const double centreError = (got.inverse().topRightCorner<3, 1>() - want.inverse().topRightCorner<3, 1>()).norm();
    const MeshDistance hull = chamferDistance(g.hull, truth, 4000, 1), final = chamferDistance(g.mesh, truth, 4000, 1);
    MESSAGE("post box scan: axis error " << axisError << " deg, centre error " << centreError << "; ICP inliers "
                                         << g.report.icp.inlierFraction << ", RMS " << g.report.icp.rmsInliers
                                         << "; Chamfer hull " << hull.percent() << "%, final " << final.percent() << "%");
    CHECK(axisError < 3.0);
    CHECK(centreError < 0.04);
    CHECK(g.report.finalTopology.ok()); // the platform's scan is the closed true mesh
    CHECK(final.percent() < hull.percent());
    CHECK(final.percent() < 1.5);
  }
}

TEST_CASE("the bear's scan is registered in its true pose") {
  const Fixture& f = bear();
  const capture::Mesh truth = readMesh(capture::truthFolderFor(f.dir) / "mesh.ply").take();
  GeometryOptions options;
  options.hullResolution = 32;
  options.targetPolygons = 1500;
  options.icp.samples = 3000;
  const Geometry g = acquireGeometry(f.set, f.silhouettes, options).take();
  REQUIRE(g.report.scanUsed);
  CHECK(g.report.finalTriangles <= 1500);
  CHECK(g.report.hullTopology.ok());
  const Eigen::Matrix4d want = matrixFrom(readJsonFile(capture::truthFolderFor(f.dir) / "truth.json").at("scan_to_object"));
  const Eigen::Matrix4d got = g.report.icp.transform;
  const double rotation = rotationAngleDeg(got.topLeftCorner<3, 3>() * want.topLeftCorner<3, 3>().transpose());
  const double translation = (got.topRightCorner<3, 1>() - want.topRightCorner<3, 1>()).norm();
  const MeshDistance hull = chamferDistance(g.hull, truth, 4000, 1), final = chamferDistance(g.mesh, truth, 4000, 1);
  MESSAGE("bear scan pose error " << rotation << " deg, " << translation << "; ICP inliers " << g.report.icp.inlierFraction
                                  << ", RMS " << g.report.icp.rmsInliers << ", iterations " << g.report.icp.iterations
                                  << "; Chamfer hull " << hull.percent() << "%, final " << final.percent() << "%");
  // Fitted to a loose hull (8 views), the pose is as good as the hull's bulges cancel.
  CHECK(rotation < 3.0);
  CHECK(translation < 0.04);
  // Not checked: convergence. On a hull of 8 views, flat facets meeting at sharp ridges, the pose may keep
  // cycling at the 1e-4 level; it is reported, and on the default rig it converges (acquire/README.md).
  CHECK(final.percent() < hull.percent());
  CHECK(final.percent() < 1.5);
}

TEST_CASE("bad scans are input errors naming the file") {
  const Fixture& f = postbox();
  GeometryOptions options;
  options.hullResolution = 32;
  options.targetPolygons = 500;
  const fs::path dir = fs::path(BTFX_TEST_OUTPUT_DIR) / "acquire";

  SUBCASE("a scan with no faces") {
    options.scan = dir / "faceless.ply";
    std::ofstream(options.scan) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"
                                   "0 0 0\n1 0 0\n0 1 0\n";
    const Result<Geometry> g = acquireGeometry(f.set, f.silhouettes, options);
    REQUIRE_FALSE(g.ok());
    CHECK(g.error().kind == ErrorKind::Input);
    CHECK(g.error().file == options.scan.string());
  }
  SUBCASE("a missing scan file") {
    options.scan = dir / "no-such-scan.ply";
    const Result<Geometry> g = acquireGeometry(f.set, f.silhouettes, options);
    REQUIRE_FALSE(g.ok());
    CHECK(g.error().file == options.scan.string());
  }
  SUBCASE("a scan of something else entirely") {
    // A long thin sliver far larger than the object: nothing of it lies near the hull.
    options.scan = dir / "sliver.ply";
    capture::Mesh sliver;
    sliver.positions = {{-20, 0, 0}, {20, 0, 0}, {0, 0.01f, 0}, {0, 0, 0.01f}};
    sliver.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    const std::vector<std::byte> bytes = capture::plyBytes(sliver);
    std::ofstream(options.scan, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    const Result<Geometry> g = acquireGeometry(f.set, f.silhouettes, options);
    REQUIRE_FALSE(g.ok());
    CHECK(g.error().describe().find("does not fit") != std::string::npos);
  }
  SUBCASE("too few target polygons") {
    options.targetPolygons = 2;
    const Result<Geometry> g = acquireGeometry(f.set, f.silhouettes, options);
    REQUIRE_FALSE(g.ok());
    CHECK(g.error().kind == ErrorKind::Input);
  }
}

TEST_CASE("OFF meshes: a well-formed one reads, a face vertex count beyond the vertices is refused before OpenMesh") {
  const fs::path dir = fs::path(BTFX_TEST_OUTPUT_DIR) / "acquire";
  fs::create_directories(dir);
  const std::string tetra = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  std::ofstream(dir / "tetra.off") << tetra;
  const Result<capture::Mesh> good = readMesh(dir / "tetra.off");
  INFO((good.ok() ? std::string() : good.error().describe()));
  REQUIRE(good.ok());
  CHECK(good.value().triangles.size() == 4);

  // The form Debian's OpenMesh never returns on: a face line announcing a huge vertex count.
  std::string huge = tetra;
  huge.replace(huge.find("3 0 2 1"), 7, "40111111111 0 2 1");
  std::ofstream(dir / "huge.off") << huge;
  const Result<capture::Mesh> bad = readMesh(dir / "huge.off");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().kind == ErrorKind::Input);
  CHECK(bad.error().file == (dir / "huge.off").string());
  CHECK(bad.error().field == "OFF");

  std::ofstream(dir / "index.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n";
  CHECK_FALSE(readMesh(dir / "index.off").ok());
  std::ofstream(dir / "short.off") << "OFF\n4 4 0\n0 0 0\n1 0 0\n";
  CHECK_FALSE(readMesh(dir / "short.off").ok());
  std::ofstream(dir / "comment.off") << "OFF\n# a comment\n" << tetra.substr(4);
  CHECK_FALSE(readMesh(dir / "comment.off").ok());
}

TEST_CASE("PLY bodies are walked before OpenMesh: a negative list count or a face index beyond the vertices is refused") {
  const fs::path dir = fs::path(BTFX_TEST_OUTPUT_DIR) / "acquire";
  fs::create_directories(dir);
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  std::ofstream(dir / "tetra_ascii.ply") << header << "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const Result<capture::Mesh> good = readMesh(dir / "tetra_ascii.ply");
  INFO((good.ok() ? std::string() : good.error().describe()));
  REQUIRE(good.ok());
  CHECK(good.value().triangles.size() == 4);
  // Debian's OpenMesh never returns on this one (a fuzzer's find: regressions/mesh/ply_ascii_negative_list_count).
  std::ofstream(dir / "negative.ply") << header << "-3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const Result<capture::Mesh> bad = readMesh(dir / "negative.ply");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().field == "PLY");
  CHECK(bad.error().message.find("face 0") != std::string::npos);
  std::ofstream(dir / "index.ply") << header << "3 0 2 9\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  CHECK_FALSE(readMesh(dir / "index.ply").ok());
  std::ofstream(dir / "short.ply") << header << "3 0 2 1\n";
  CHECK_FALSE(readMesh(dir / "short.ply").ok());
  // Binary: btfx's own writer, then the same bytes cut short.
  capture::Mesh tetra;
  tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::vector<std::byte> bytes = capture::plyBytes(tetra);
  std::ofstream(dir / "tetra_binary.ply", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  CHECK(readMesh(dir / "tetra_binary.ply").ok());
  bytes.resize(bytes.size() - 5);
  std::ofstream(dir / "cut_binary.ply", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  CHECK_FALSE(readMesh(dir / "cut_binary.ply").ok());
}
