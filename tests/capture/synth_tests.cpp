// btfx synth end to end on the small rig at tiny sizes: the set reads back, blank slots are exactly the
// listed ones, the same seed gives the same bytes, the rig.json written projects the object where the
// images show it, ground truth and scan are where FORMAT.md says.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "capture/format/capture_set.h"
#include "capture/format/rig_json.h"
#include "capture/objects/object.h"
#include "capture/synth/synth.h"
#include "base/json.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

using namespace btfx;
using namespace btfx::capture;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(BTFX_TEST_OUTPUT_DIR) / "capture" / name;
  fs::remove_all(p);
  fs::remove_all(truthFolderFor(p));
  fs::create_directories(p.parent_path());
  return p;
}

SynthOptions tiny(const std::string& object, const fs::path& out) {
  SynthOptions o;
  o.object = object;
  o.output = out;
  o.width = 48;
  o.height = 40;
  o.rig = "small";
  o.triangles = 2000;
  o.latticeViews = o.novelViews = 2;
  return o;
}

std::map<std::string, std::string> filesOf(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      out[fs::relative(e.path(), dir).string()] = std::string(std::istreambuf_iterator<char>(in), {});
    }
  return out;
}

} // namespace

TEST_CASE("synth writes a capture set whose blank slots are exactly the listed ones") {
  const fs::path dir = scratch("synth-postbox");
  const SynthReport r = runSynth(tiny("postbox", dir));
  CHECK(r.images == 88);
  CHECK(r.missing == 8);
  Result<CaptureSet> set = readCaptureSet(dir);
  REQUIRE_MESSAGE(set.ok(), (set.ok() ? "" : set.error().describe()));
  const Rig& rig = set.value().rig;
  CHECK(rig.missing == occludedSlots(rig));
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "images")) {
    (void)e;
    ++files;
  }
  CHECK(files == rig.slotCount() - rig.missing.size());
  for (const Slot& s : rig.allSlots()) CHECK(fs::exists(dir / slotFileName(s)) == !rig.isMissing(s));
  // Every missing slot has its lamp on the camera arc at lamp-circle index 0.
  for (const Slot& s : rig.missing) {
    CHECK(s.g == 0);
    CHECK(s.d == 1);
  }
  // Ground truth beside, never inside.
  CHECK_FALSE(fs::exists(dir / "truth.json"));
  CHECK(fs::exists(truthFolderFor(dir) / "truth.json"));
  CHECK(fs::exists(truthFolderFor(dir) / "mesh.ply"));
  CHECK(fs::exists(truthFolderFor(dir) / "material.json"));
}

TEST_CASE("the images show the object where rig.json projects it") {
  const fs::path dir = scratch("synth-projection");
  SynthOptions o = tiny("can", dir);
  o.width = 96;
  o.height = 80;
  o.noiseSigma = 0;
  runSynth(o);
  Result<CaptureSet> set = readCaptureSet(dir);
  REQUIRE(set.ok());
  const Rig& rig = set.value().rig;
  const Object can = makeBuiltinObject("can", 2000);
  for (const Slot s : {Slot{0, 0, 1, 0}, Slot{1, 1, 2, 2}, Slot{3, 0, 0, 2}}) {
    const cv::Mat image = cv::imread((dir / slotFileName(s)).string());
    const cv::Mat background = cv::imread((dir / rig.cameras[size_t(s.b)].background).string());
    cv::Mat diff;
    cv::absdiff(image, background, diff);
    cv::Mat mask;
    cv::cvtColor(diff, mask, cv::COLOR_BGR2GRAY);
    const cv::Rect drawn = cv::boundingRect(mask > 0);
    // The bounding box of the projected true mesh.
    const RigCamera& c = rig.cameras[size_t(s.b)];
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const Vec3& p : can.mesh.positions) {
      const Eigen::Vector3d w = rotationY(s.a * rig.turntableStepDeg) * Eigen::Vector3d(p.x, p.y, p.z);
      const Eigen::Vector3d q = c.K * (c.worldToCamera.topLeftCorner<3, 3>() * w + c.worldToCamera.topRightCorner<3, 1>());
      x0 = std::min(x0, q.x() / q.z());
      x1 = std::max(x1, q.x() / q.z());
      y0 = std::min(y0, q.y() / q.z());
      y1 = std::max(y1, q.y() / q.z());
    }
    // A pixel is drawn when the object covers part of it: the box edges agree to within a pixel.
    CHECK(std::abs(drawn.x - x0) < 1.0);
    CHECK(std::abs(drawn.y - y0) < 1.0);
    CHECK(std::abs(drawn.x + drawn.width - 1 - x1) < 1.0);
    CHECK(std::abs(drawn.y + drawn.height - 1 - y1) < 1.0);
  }
}

TEST_CASE("the same seed gives identical files, another seed other noise") {
  const fs::path a = scratch("synth-seed-a"), b = scratch("synth-seed-b"), c = scratch("synth-seed-c");
  SynthOptions o = tiny("bear", a);
  o.triangles = 1000;
  o.scan = true;
  o.seed = 7;
  runSynth(o);
  o.output = b;
  o.threads = 1; // thread count must not matter
  runSynth(o);
  o.output = c;
  o.seed = 8;
  runSynth(o);
  const auto fa = filesOf(a), fb = filesOf(b), fc = filesOf(c);
  CHECK(fa.size() == 88 + 2 + 1 + 1); // images, backgrounds, rig.json, scan.ply
  CHECK(fa == fb);
  // truth.json names its capture folder; everything else in the truth is byte-identical.
  auto ta = filesOf(truthFolderFor(a)), tb = filesOf(truthFolderFor(b));
  CHECK(ta.size() == 2 + 1 + 10 * 4); // mesh, material, truth.json; 2 views of 5 kinds: image, scene, backdrop, mask
  ta.erase("truth.json");
  tb.erase("truth.json");
  CHECK(ta == tb);
  CHECK(fa.at("images/a01_b00_g02_d00.png") != fc.at("images/a01_b00_g02_d00.png"));
}

TEST_CASE("ground truth: scene files in the render form, on and off the lattice") {
  const fs::path dir = scratch("synth-truth");
  SynthOptions o = tiny("postbox", dir);
  o.scan = true;
  runSynth(o);
  const fs::path truth = truthFolderFor(dir);
  const nlohmann::json index = readJsonFile(truth / "truth.json");
  CHECK(index["format"] == "btfx-truth");
  CHECK(index["views"].size() == 10); // 2 of each kind: lattice, novel, view_off, light_off, both_off
  CHECK(index.contains("scan_to_object"));
  const Rig rig = readRigFile(dir / "rig.json").take();
  int lattice = 0, novel = 0;
  for (const auto& v : index["views"]) {
    const nlohmann::json scene = readJsonFile(truth / v["scene"].get<std::string>());
    const JsonField f(scene, "scene");
    CHECK(f["camera"]["K"].numbers(9).size() == 9);
    CHECK(f["camera"]["world_to_camera"].numbers(16).size() == 16);
    CHECK(f["camera"]["image_size"][0].integer(1, 10000) == 48);
    const std::vector<double> l = f["light"]["direction"].numbers(3);
    CHECK(std::hypot(l[0], l[1], l[2]) == doctest::Approx(1.0));
    const double turntable = f["turntable_deg"].number();
    const cv::Mat image = cv::imread((truth / v["image"].get<std::string>()).string());
    CHECK(image.cols == 48);
    // The backdrop alone and the object's coverage: the image is the backdrop where the mask is 0.
    const cv::Mat background = cv::imread((truth / v["background"].get<std::string>()).string());
    const cv::Mat mask = cv::imread((truth / v["mask"].get<std::string>()).string(), cv::IMREAD_GRAYSCALE);
    REQUIRE(background.size() == image.size());
    REQUIRE(mask.size() == image.size());
    int object = 0, backdropDiffers = 0;
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x) {
        object += mask.at<uint8_t>(y, x) == 255;
        if (mask.at<uint8_t>(y, x) == 0) { // no object, or under 1/510 of the pixel: at most a code off
          const cv::Vec3b d = image.at<cv::Vec3b>(y, x), e = background.at<cv::Vec3b>(y, x);
          for (int k = 0; k < 3; ++k) backdropDiffers += std::abs(int(d[k]) - int(e[k])) > 1;
        }
      }
    CHECK(object > 50);
    CHECK(backdropDiffers == 0);
    const std::string kind = v["kind"];
    if (kind == "view_off" || kind == "light_off" || kind == "both_off") {
      // Turntable 0; the off direction half a step off in azimuth and midway between lattice elevations
      // the other on it.
      CHECK(turntable == 0.0);
      const Eigen::Vector3d light(l[0], l[1], l[2]);
      RigCamera camera;
      const std::vector<double> m = f["camera"]["world_to_camera"].numbers(16);
      for (int i = 0; i < 16; ++i) camera.worldToCamera(i / 4, i % 4) = m[size_t(i)];
      const Eigen::Vector3d view = cameraCentre(camera).normalized();
      CHECK(view.dot(light) < std::cos(20.0 * 3.14159265358979 / 180.0));
      const double step = rig.turntableStepDeg;
      const double viewAz = std::fmod(azimuthDeg(view) + step / 4, step) - step / 4; // near 0 on the lattice
      const double lightAz = std::fmod(azimuthDeg(light) + step / 4, step) - step / 4;
      CHECK(std::abs(viewAz - (kind != "light_off" ? step / 2 : 0)) < 1e-6);
      CHECK(std::abs(lightAz - (kind != "view_off" ? step / 2 : 0)) < 1e-6);
    }
    if (v["kind"] == "lattice") {
      ++lattice;
      const Slot s{v["slot"][0], v["slot"][1], v["slot"][2], v["slot"][3]};
      CHECK(turntable == doctest::Approx(s.a * rig.turntableStepDeg));
      const Eigen::Vector3d lw = lightDirectionWorld(rig, s.g, s.d);
      CHECK((lw - Eigen::Vector3d(l[0], l[1], l[2])).norm() < 1e-9);
    } else if (kind == "novel") {
      ++novel;
      CHECK(std::fmod(turntable, 30.0) > 1.0);
    }
  }
  CHECK(lattice == 2);
  CHECK(novel == 2);
  // The scan is the true mesh moved by the inverse of scan_to_object, plus range noise; another PLY
  // reader (OpenMesh) opens both meshes.
  CHECK(readCaptureSet(dir).value().scan == dir / "scan.ply");
  using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;
  OMesh scan, mesh;
  REQUIRE(OpenMesh::IO::read_mesh(scan, (dir / "scan.ply").string()));
  REQUIRE(OpenMesh::IO::read_mesh(mesh, (truth / "mesh.ply").string()));
  REQUIRE(scan.n_vertices() == mesh.n_vertices());
  CHECK(scan.n_faces() == mesh.n_faces());
  const std::vector<double> m = JsonField(index, "truth.json")["scan_to_object"].numbers(16);
  Eigen::Matrix4d scanToObject;
  for (int i = 0; i < 16; ++i) scanToObject(i / 4, i % 4) = m[size_t(i)];
  double worst = 0, sum = 0;
  for (size_t i = 0; i < scan.n_vertices(); ++i) {
    const auto s = scan.point(OMesh::VertexHandle(int(i)));
    const auto t = mesh.point(OMesh::VertexHandle(int(i)));
    const Eigen::Vector4d back = scanToObject * Eigen::Vector4d(s[0], s[1], s[2], 1);
    const double e = (back.head<3>() - Eigen::Vector3d(t[0], t[1], t[2])).norm();
    worst = std::max(worst, e);
    sum += e;
  }
  CHECK(worst < 6 * 0.002);                                        // range noise sigma 0.002
  CHECK(sum / double(scan.n_vertices()) > 0.0005);                  // and there is noise
  CHECK((scanToObject - Eigen::Matrix4d::Identity()).norm() > 0.1); // and a pose
}

TEST_CASE("built-in objects: closed, consistently oriented meshes near the requested size") {
  for (const std::string& name : builtinObjectNames()) {
    CAPTURE(name);
    const Object o = makeBuiltinObject(name, 3000);
    CHECK(o.mesh.triangles.size() > 2000);
    CHECK(o.mesh.triangles.size() <= 3300);
    // Every directed edge appears once and its reverse once: closed and consistently oriented.
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (const auto& t : o.mesh.triangles)
      for (int i = 0; i < 3; ++i) ++edges[{t[size_t(i)], t[size_t((i + 1) % 3)]}];
    size_t bad = 0;
    for (const auto& [e, n] : edges)
      if (n != 1 || !edges.count({e.second, e.first})) ++bad;
    CHECK(bad == 0);
    // Outward: the signed volume is positive.
    double volume = 0;
    for (const auto& t : o.mesh.triangles) {
      const Vec3 a = o.mesh.positions[t[0]], b = o.mesh.positions[t[1]], c = o.mesh.positions[t[2]];
      volume += dot(a, cross(b, c)) / 6.0;
    }
    CHECK(volume > 0.2);
    Vec3 centre;
    float radius;
    boundingSphere(o.mesh, centre, radius);
    CHECK(radius < 1.15f);
    CHECK(length(centre) < 0.2f);
  }
  CHECK_THROWS_WITH_AS(makeBuiltinObject("teapot"), doctest::Contains("unknown object"), Failure);
  CHECK_THROWS_WITH_AS(makeBuiltinObject("can", 10), doctest::Contains("--triangles"), Failure);
}
