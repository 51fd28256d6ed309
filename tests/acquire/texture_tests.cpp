// The texture half of acquisition: the texel lattice the engine shares, re-indexing on the rig's lattice,
// the depth test, and the texture stage on the small rig (truth, missing slots, an unreadable image,
// thread count and batching not changing a byte).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "acquire/database_assembly.h"
#include "acquire/reindex.h"
#include "acquire/texture_sampler.h"
#include "acquire/texture_stage.h"
#include "acquire/truth_metrics.h"
#include "capture/format/rig_json.h"
#include "format/btf_database.h"
#include "image/srgb.h"
#include "small_capture.h"

using namespace btfx;
using namespace btfx::acquire;
namespace fs = std::filesystem;

namespace {

std::string bytesOf(const fs::path& p) {
  std::string out(size_t(fs::file_size(p)), '\0');
  std::ifstream(p, std::ios::binary).read(out.data(), std::streamsize(out.size()));
  return out;
}

struct SmallRun {
  capture::CaptureSet set;
  capture::Mesh mesh;
  Silhouettes silhouettes;
};

const SmallRun& smallRun() {
  static const SmallRun run = [] {
    SmallRun r;
    r.set = capture::readCaptureSet(testing::smallCapture()).take();
    r.mesh = readMesh(capture::truthFolderFor(testing::smallCapture()) / "mesh.ply").take();
    r.silhouettes = testing::meshSilhouettes(r.set, r.mesh);
    return r;
  }();
  return run;
}

TextureOptions smallOptions(int threads = 2) {
  TextureOptions o;
  o.texelsPerEdge = 4;
  o.threads = threads;
  return o;
}

} // namespace

TEST_CASE("the texel lattice is the shader's: index r n - r (r - 1) / 2 + c at (c, r) / (n - 1)") {
  for (size_t n : {1, 2, 5, 16}) {
    const std::vector<TexelCoord> l = texelLattice(n);
    REQUIRE(l.size() == n * (n + 1) / 2);
    std::set<size_t> seen;
    for (size_t r = 0; r < n; ++r)
      for (size_t c = 0; c + r < n; ++c) {
        const size_t i = texelIndex(n, r, c);
        CHECK(i < l.size());
        seen.insert(i);
        if (n > 1) {
          CHECK(l[i].s0 == doctest::Approx(double(c) / double(n - 1)));
          CHECK(l[i].s1 == doctest::Approx(double(r) / double(n - 1)));
        }
      }
    CHECK(seen.size() == l.size());
  }
  CHECK(texelCount(16) == 136);
  // Corners: texel (0, 0) is v0, (0, n-1) is v1, (n-1, 0) is v2 (shader: corner k has coordinates
  // (0,0), (1,0), (0,1)).
  capture::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  const std::vector<TexelCoord> l = texelLattice(16);
  CHECK(texelPoint(m, 0, l[texelIndex(16, 0, 15)]).x == doctest::Approx(1));
  CHECK(texelPoint(m, 0, l[texelIndex(16, 15, 0)]).y == doctest::Approx(1));
}

TEST_CASE("re-indexing: every slot's view and light directions lie on their lattice points") {
  for (const capture::Rig& rig : {capture::defaultRig(64, 64), capture::smallRig(64, 64)}) {
    capture::CaptureSet set;
    set.rig = rig;
    set.lattice = capture::validateRigLattice(rig, "rig.json");
    const format::Grid grid = databaseGrid(set, 16);
    CHECK(grid.textures() == rig.slotCount());
    std::set<size_t> textures;
    for (const capture::Slot& s : rig.allSlots()) {
      const capture::LatticeIndex i = capture::latticeIndex(rig, set.lattice, s);
      const Eigen::Vector3d v = capture::viewDirectionObject(rig, s), l = capture::lightDirectionObject(rig, s);
      CHECK(std::acos(std::min(1.0, v.dot(latticeViewDirection(set.lattice, i)))) < 1e-6);
      CHECK(std::acos(std::min(1.0, l.dot(latticeLightDirection(set.lattice, i)))) < 1e-6);
      textures.insert(slotTexture(set, grid, s));
    }
    CHECK(textures.size() == rig.slotCount()); // one slot per texture, none twice
    CHECK(*textures.rbegin() == grid.textures() - 1);
  }
}

TEST_CASE("the depth raster hides a triangle behind another") {
  const capture::Rig rig = capture::smallRig(64, 64);
  // Camera 0 at turntable 0 looks from +z: a big square at z = 0.5 between a small triangle in front of
  // it and one behind it.
  capture::Mesh m;
  m.positions = {{-0.1f, -0.1f, 0.6f}, {0.1f, -0.1f, 0.6f}, {0, 0.1f, 0.6f}, {-0.1f, -0.1f, -0.5f}, {0.1f, -0.1f, -0.5f},
                 {0, 0.1f, -0.5f},   {-1, -1, 0.5f},      {1, -1, 0.5f},   {1, 1, 0.5f},       {-1, 1, 0.5f}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {6, 8, 9}};
  const ViewProjection view(rig, 0, 0);
  const DepthRaster depth(m, view);
  const std::vector<TexelCoord> l = texelLattice(4);
  for (const TexelCoord& s : l) {
    CHECK(depth.visible(view.project(texelPoint(m, 0, s)), 0.01f));
    CHECK_FALSE(depth.visible(view.project(texelPoint(m, 1, s)), 0.01f));
  }
}

TEST_CASE("small rig: the database opens, has the mesh's polygons, missing slots are missing, values near truth") {
  const SmallRun& run = smallRun();
  const fs::path db = testing::scratchDir("small.btfdb");
  const TextureReport report = writeTextureDatabase(run.set, run.mesh, run.silhouettes, smallOptions(), db);
  format::DatabaseReader reader = format::DatabaseReader::open(db).take();
  const format::DatabaseInfo& info = reader.info();
  REQUIRE(info.polygonCount() == run.mesh.triangles.size());
  CHECK(info.grid.texels == 10);
  CHECK(info.grid.textures() == 96);
  CHECK(info.hasAlpha);
  // The small rig's lattice: cameras at elevations 0 and 30, lamps at -30, 30, 90.
  CHECK(info.viewElevationStartDeg == doctest::Approx(0).epsilon(1e-4));
  CHECK(info.lightElevationStartDeg == doctest::Approx(-30));
  CHECK(info.stepDegrees[0] == doctest::Approx(90));
  CHECK(info.stepDegrees[1] == doctest::Approx(30));
  CHECK(info.stepDegrees[3] == doctest::Approx(60));
  size_t present = 0;
  for (size_t p = 0; p < info.polygonCount(); ++p) {
    const format::PolygonTextures rec = reader.read(p).take();
    for (const capture::Slot& s : run.set.rig.missing) CHECK(rec.present[slotTexture(run.set, info.grid, s)] == 0);
    for (size_t t = 0; t < info.grid.textures(); ++t) {
      present += rec.present[t];
      if (!rec.present[t])
        for (size_t k = 0; k < info.grid.texels; ++k) CHECK(rec.values[t * info.grid.texels + k] == 0);
    }
  }
  CHECK(present == report.present);
  MESSAGE("present " << report.present << " of " << report.textures << ", unseen " << report.unseen << ", partial views "
                     << report.partial << ", boundary textures " << report.boundaryTextures);
  CHECK(report.missingSlot == info.polygonCount() * 8);
  // Under half of the post box's polygons face a given camera (43-55% here); 3/4 of those are seen whole.
  CHECK(double(report.present) > 0.25 * double(report.textures));
  const TextureTruthError e =
      textureErrorAgainstTruth(db, run.set, capture::truthFolderFor(testing::smallCapture()), 40, 2).take();
  CHECK(e.comparedTextures > 100);
  MESSAGE("texture RMS vs truth " << e.rmsCodes << " codes, mean abs " << e.meanAbsCodes << ", opaque texels " << e.opaqueRmsCodes
                                  << " (" << e.opaqueFraction << "), missing " << e.missingFraction);
  // At 96 x 96 a texel spans about a pixel and a quarter of the compared texels lie in the contour's mixed
  // band (stored as photographed, with alpha): camera noise is 2 codes, bilinear blur across the post box's
  // rings and slot and the one-pixel reach of the depth test add the rest (measured 9.2 opaque, 15.3 all).
  CHECK(e.opaqueRmsCodes < 12.0);
  CHECK(e.rmsCodes < 20.0);
  CHECK(e.missingFraction == doctest::Approx(double(report.textures - report.present) / double(report.textures)));
}

TEST_CASE("small rig: same bytes for 1 and 2 threads and for one batch or many") {
  const SmallRun& run = smallRun();
  const fs::path one = testing::scratchDir("threads1.btfdb"), two = testing::scratchDir("threads2.btfdb"),
                 batched = testing::scratchDir("batched.btfdb");
  writeTextureDatabase(run.set, run.mesh, run.silhouettes, smallOptions(1), one);
  writeTextureDatabase(run.set, run.mesh, run.silhouettes, smallOptions(2), two);
  TextureOptions small = smallOptions(2);
  small.memoryBudgetBytes = 200 * PolygonBatch::bytesPerPolygon(databaseGrid(run.set, 4), 3, true);
  const TextureReport r = writeTextureDatabase(run.set, run.mesh, run.silhouettes, small, batched);
  CHECK(r.batches > 2);
  // Every present image decoded once, through the spill file, which is gone afterwards.
  CHECK(r.imagesDecoded == run.set.rig.slotCount() - run.set.rig.missing.size());
  CHECK(r.spillBytes > 0);
  for (const auto& entry : fs::directory_iterator(batched.parent_path()))
    CHECK(entry.path().filename().string().find(".spill") == std::string::npos);
  const std::string a = bytesOf(one);
  CHECK(!a.empty());
  CHECK(a == bytesOf(two));
  CHECK(a == bytesOf(batched));
}

TEST_CASE("an unreadable image is an input error naming it, and no database is left") {
  const SmallRun& run = smallRun();
  const fs::path copy = testing::scratchDir("corrupt-capture");
  fs::copy(testing::smallCapture(), copy, fs::copy_options::recursive);
  // Keep the PNG header (the capture set still validates) and cut the pixel data.
  const fs::path image = copy / capture::slotFileName({1, 0, 2, 0});
  std::string bytes = bytesOf(image);
  bytes.resize(100);
  std::ofstream(image, std::ios::binary | std::ios::trunc) << bytes;
  const capture::CaptureSet set = capture::readCaptureSet(copy).take();
  const fs::path db = testing::scratchDir("corrupt.btfdb");
  try {
    writeTextureDatabase(set, run.mesh, run.silhouettes, smallOptions(), db);
    FAIL("expected an input error");
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().describe().find("a01_b00_g02_d00.png") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(db));
  for (const auto& e : fs::directory_iterator(db.parent_path()))
    CHECK(e.path().filename().string().find("corrupt.btfdb.tmp") == std::string::npos);
}

TEST_CASE("the image decoder's sRGB table equals the exact sRGB curve per code") {
  const SmallRun& run = smallRun();
  for (const capture::Slot& s : {capture::Slot{0, 0, 0, 0}, capture::Slot{3, 1, 2, 2}}) {
    const cv::Mat decoded = capture::loadCaptureImage(run.set, s).take();
    const cv::Mat codes = cv::imread(run.set.image(s).string(), cv::IMREAD_COLOR);
    REQUIRE(decoded.type() == CV_32FC3);
    REQUIRE(codes.type() == CV_8UC3);
    REQUIRE(decoded.size() == codes.size());
    cv::Mat exact(codes.size(), CV_32FC3);
    for (int y = 0; y < codes.rows; ++y)
      for (int x = 0; x < codes.cols; ++x)
        for (int c = 0; c < 3; ++c) exact.at<cv::Vec3f>(y, x)[c] = float(image::srgbToLinear(codes.at<cv::Vec3b>(y, x)[c] / 255.0));
    CHECK(cv::norm(decoded, exact, cv::NORM_INF) < 1e-5);
  }
}
