// The btfx-capture format: writer and validating reader, every bad-input case named by file and field.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <opencv2/imgcodecs.hpp>

#include "capture/format/capture_set.h"
#include "capture/format/capture_writer.h"
#include "image/image_header.h"
#include "capture/format/rig_json.h"
#include "base/json.h"

using namespace btfx;
using namespace btfx::capture;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(BTFX_TEST_OUTPUT_DIR) / "capture" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

// A small-rig capture of 8x8 grey images: the format without the renderer.
fs::path writeTinyCapture(const std::string& name) {
  const fs::path dir = scratch(name);
  CaptureWriter writer(dir, smallRig(8, 8));
  const cv::Mat image(8, 8, CV_8UC3, cv::Scalar(40, 80, 120));
  for (int b = 0; b < int(writer.rig().cameras.size()); ++b) writer.writeBackground(b, image);
  for (const Slot& s : writer.rig().allSlots())
    if (!writer.rig().isMissing(s)) writer.writeImage(s, image);
  writer.commit();
  return dir;
}

nlohmann::json loadRig(const fs::path& dir) { return readJsonFile(dir / "rig.json"); }

void saveRig(const fs::path& dir, const nlohmann::json& j) {
  std::ofstream(dir / "rig.json") << j.dump(1);
}

// Reads the set and returns the error text; fails the test if the set reads.
std::string readError(const fs::path& dir) {
  Result<CaptureSet> r = readCaptureSet(dir);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().kind == ErrorKind::Input);
  CHECK(r.error().exitCode() == 2);
  return r.error().describe();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

TEST_CASE("a written capture set reads back with its rig, images and lattice") {
  const fs::path dir = writeTinyCapture("roundtrip");
  Result<CaptureSet> r = readCaptureSet(dir);
  REQUIRE(r.ok());
  const CaptureSet& set = r.value();
  const Rig expected = smallRig(8, 8);
  CHECK(set.rig.width == 8);
  CHECK(set.rig.cameras.size() == expected.cameras.size());
  CHECK(set.rig.missing == expected.missing);
  CHECK(set.rig.slotCount() == 96);
  CHECK(set.rig.missing.size() == 8);
  CHECK((set.rig.cameras[1].worldToCamera - expected.cameras[1].worldToCamera).cwiseAbs().maxCoeff() < 1e-12);
  for (const Slot& s : set.rig.allSlots()) CHECK(set.image(s).empty() == set.rig.isMissing(s));
  CHECK(set.scan.empty());
  CHECK(set.lattice.viewElevationStepDeg == doctest::Approx(30));
  CHECK(set.lattice.lightElevationStepDeg == doctest::Approx(60));

  Result<cv::Mat> image = loadCaptureImage(set, {0, 0, 1, 0});
  REQUIRE(image.ok());
  CHECK(image.value().type() == CV_32FC3);
  // sRGB 120 decodes to linear 0.1878.
  CHECK(image.value().at<cv::Vec3f>(3, 3)[2] == doctest::Approx(0.1878).epsilon(0.01));
  CHECK(fs::exists(dir / "background" / "cam1.png"));
  // No staging folders are left beside the set.
  int siblings = 0;
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    if (e.path().filename().string().rfind("roundtrip", 0) == 0) ++siblings;
  CHECK(siblings == 1);
}

TEST_CASE("default rig: 2592 slots, 108 missing, the issue's lattice re-indexing") {
  const Rig rig = defaultRig(64, 64);
  CHECK(rig.slotCount() == 2592);
  CHECK(rig.missing.size() == 108);
  for (const Slot& s : rig.missing) {
    CHECK(s.g == 0);
    CHECK((s.d == 2 || s.d == 3 || s.d == 4));
  }
  const Lattice lattice = validateRigLattice(rig, "rig");
  for (const Slot& s : rig.allSlots()) {
    const LatticeIndex i = latticeIndex(rig, lattice, s);
    CHECK(i.vTheta == (12 - s.a) % 12);
    CHECK(i.vPhi == s.b);
    CHECK(i.lTheta == ((s.g - s.a) % 12 + 12) % 12);
    CHECK(i.lPhi == s.d);
    // The lattice point's directions are the slot's directions in the object frame.
    const Eigen::Vector3d v = directionFromAngles(i.vTheta * 30.0, i.vPhi * 30.0);
    CHECK((v - viewDirectionObject(rig, s)).norm() < 1e-9);
    const Eigen::Vector3d l = directionFromAngles(i.lTheta * 30.0, -60.0 + i.lPhi * 30.0);
    CHECK((l - lightDirectionObject(rig, s)).norm() < 1e-9);
  }
}

TEST_CASE("bad rig.json fields are named by file and field") {
  const fs::path dir = writeTinyCapture("badrig");
  const nlohmann::json good = loadRig(dir);
  auto expectError = [&](auto mutate, const std::string& field, const std::string& words) {
    nlohmann::json j = good;
    mutate(j);
    saveRig(dir, j);
    const std::string e = readError(dir);
    CHECK_MESSAGE(contains(e, "rig.json"), e);
    CHECK_MESSAGE(contains(e, field), e);
    CHECK_MESSAGE(contains(e, words), e);
  };
  SUBCASE("missing field") {
    expectError([](nlohmann::json& j) { j.erase("lamps"); }, "lamps", "missing field");
    expectError([](nlohmann::json& j) { j["cameras"][1].erase("K"); }, "cameras[1].K", "missing field");
    expectError([](nlohmann::json& j) { j["turntable"].erase("step_deg"); }, "turntable.step_deg", "missing field");
    expectError([](nlohmann::json& j) { j.erase("missing"); }, "missing", "missing field");
  }
  SUBCASE("wrong format, version, types and counts") {
    expectError([](nlohmann::json& j) { j["format"] = "other"; }, "format", "btfx-capture");
    expectError([](nlohmann::json& j) { j["version"] = 2; }, "version", "unsupported version 2");
    expectError([](nlohmann::json& j) { j["image_size"] = {8}; }, "image_size", "[width, height]");
    expectError([](nlohmann::json& j) { j["cameras"][0]["K"] = {1, 2, 3}; }, "cameras[0].K", "9 numbers");
    expectError([](nlohmann::json& j) { j["cameras"][0]["K"][1] = 0.5; }, "cameras[0].K", "[fx, 0, cx");
    expectError([](nlohmann::json& j) { j["turntable"]["count"] = 5; }, "turntable", "360");
    expectError([](nlohmann::json& j) { j["lamp_circle"]["count"] = 3; j["lamp_circle"]["step_deg"] = 120; },
                "lamp_circle", "turntable's steps");
    expectError([](nlohmann::json& j) { j["cameras"][0]["background"] = "../x.png"; }, "cameras[0].background",
                "inside the capture folder");
  }
  SUBCASE("non-rigid world_to_camera") {
    expectError([](nlohmann::json& j) { j["cameras"][1]["world_to_camera"][0] = 1.1 * j["cameras"][1]["world_to_camera"][0].get<double>(); },
                "cameras[1].world_to_camera", "not a rigid transform");
    expectError([](nlohmann::json& j) { j["cameras"][0]["world_to_camera"][15] = 2.0; }, "cameras[0].world_to_camera",
                "last row");
    // A reflection is orthonormal but not a rotation.
    expectError([](nlohmann::json& j) { for (int i = 0; i < 3; ++i) j["cameras"][0]["world_to_camera"][i] = -j["cameras"][0]["world_to_camera"][i].get<double>(); },
                "cameras[0].world_to_camera", "not a rigid transform");
  }
  SUBCASE("non-unit direction") {
    expectError([](nlohmann::json& j) { j["lamps"][2]["direction"] = {0, 0.9, 0}; }, "lamps[2].direction",
                "not a unit vector");
    expectError([](nlohmann::json& j) { j["lamps"][2]["direction"] = {0, "up", 0}; }, "lamps[2].direction[1]",
                "expected a number");
  }
  SUBCASE("directions off an even angular lattice") {
    // Lamp 2 at elevation 80 instead of 90 (lattice -30 + 2 x 60).
    const Eigen::Vector3d off = directionFromAngles(0, 80);
    expectError([&](nlohmann::json& j) { j["lamps"][2]["direction"] = {off.x(), off.y(), off.z()}; },
                "lamps[2].direction", "off the even lattice");
    // Lamp 0 at azimuth 45 with a 90 degree lamp-circle step.
    const Eigen::Vector3d az = directionFromAngles(45, -30);
    expectError([&](nlohmann::json& j) { j["lamps"][0]["direction"] = {az.x(), az.y(), az.z()}; },
                "lamps[0].direction", "not a multiple");
    // Camera 1 moved to azimuth 20 (turntable step 90).
    const Rig moved = [] {
      Rig r = smallRig(8, 8);
      r.cameras[1] = lookAtOrigin(4, 20, 30, 12, 8, 8);
      return r;
    }();
    const nlohmann::json cam = rigToJson(moved)["cameras"][1]["world_to_camera"];
    expectError([&](nlohmann::json& j) { j["cameras"][1]["world_to_camera"] = cam; }, "cameras[1].world_to_camera",
                "not a multiple");
  }
  SUBCASE("bad missing list") {
    expectError([](nlohmann::json& j) { j["missing"].push_back({9, 0, 0, 0}); }, "missing[8][0]", "in [0, 3]");
    expectError([](nlohmann::json& j) { j["missing"].push_back(j["missing"][0]); }, "missing", "listed twice");
    expectError([](nlohmann::json& j) { j["missing"].push_back({0, 0}); }, "missing[8]", "[a, b, g, d]");
  }
  SUBCASE("not JSON") {
    std::ofstream(dir / "rig.json") << "{\"format\": ";
    const std::string e = readError(dir);
    CHECK(contains(e, "not valid JSON"));
  }
}

TEST_CASE("bad image files are named") {
  SUBCASE("an image of the wrong size") {
    const fs::path dir = writeTinyCapture("wrongsize");
    cv::imwrite((dir / "images" / "a01_b00_g02_d01.png").string(), cv::Mat(8, 9, CV_8UC3, cv::Scalar(0)));
    const std::string e = readError(dir);
    CHECK_MESSAGE(contains(e, "a01_b00_g02_d01.png: image is 9x8, rig.json image_size is 8x8"), e);
  }
  SUBCASE("a background of the wrong size") {
    const fs::path dir = writeTinyCapture("wrongbg");
    cv::imwrite((dir / "background" / "cam1.png").string(), cv::Mat(4, 8, CV_8UC3, cv::Scalar(0)));
    CHECK(contains(readError(dir), "cam1.png: image is 8x4"));
  }
  SUBCASE("an image neither present nor listed missing") {
    const fs::path dir = writeTinyCapture("absent");
    fs::remove(dir / "images" / "a03_b01_g03_d02.png");
    const std::string e = readError(dir);
    CHECK_MESSAGE(contains(e, "a03_b01_g03_d02.png: image is neither present nor listed"), e);
  }
  SUBCASE("an image present and listed missing") {
    const fs::path dir = writeTinyCapture("both");
    fs::copy_file(dir / "images" / "a00_b00_g00_d00.png", dir / "images" / "a00_b00_g00_d01.png");
    CHECK(contains(readError(dir), "a00_b00_g00_d01.png: image is present but rig.json lists it"));
  }
  SUBCASE("an image beyond the counts") {
    const fs::path dir = writeTinyCapture("beyond");
    fs::copy_file(dir / "images" / "a00_b00_g00_d00.png", dir / "images" / "a07_b00_g00_d00.png");
    CHECK(contains(readError(dir), "a07_b00_g00_d00.png: slot index beyond"));
  }
  SUBCASE("a missing background") {
    const fs::path dir = writeTinyCapture("nobg");
    fs::remove(dir / "background" / "cam0.png");
    CHECK(contains(readError(dir), "cameras[0].background: the file"));
  }
  SUBCASE("a truncated or foreign image") {
    const fs::path dir = writeTinyCapture("truncated");
    std::ofstream(dir / "images" / "a02_b01_g01_d00.png", std::ios::binary) << "\x89PNG\r\n";
    CHECK(contains(readError(dir), "a02_b01_g01_d00.png: not a PNG or OpenEXR image"));
  }
  SUBCASE("no rig.json") {
    const fs::path dir = writeTinyCapture("norig");
    fs::remove(dir / "rig.json");
    CHECK(contains(readError(dir), "cannot open the file"));
  }
}

TEST_CASE("image headers: every truncated prefix of a valid header is an error, never a crash") {
  const fs::path dir = scratch("headers");
  fs::create_directories(dir);
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(5, 7, CV_16UC3, cv::Scalar(1000)), png);
  const auto bytes = std::as_bytes(std::span(png.data(), png.size()));
  Result<image::ImageHeader> full = image::parseImageHeader(bytes, "x.png");
  REQUIRE(full.ok());
  CHECK(full.value().width == 7);
  CHECK(full.value().height == 5);
  CHECK(full.value().bitDepth == 16);
  for (size_t n = 0; n < 29; ++n) CHECK_FALSE(image::parseImageHeader(bytes.first(n), "x.png").ok());

  // A hand-made EXR header: magic, version 2, one attribute "dataWindow" box2i (0,0)-(10,3), end.
  std::vector<std::byte> exr;
  auto put = [&](const void* p, size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    exr.insert(exr.end(), b, b + n);
  };
  const unsigned char magic[8] = {0x76, 0x2F, 0x31, 0x01, 2, 0, 0, 0};
  put(magic, 8);
  put("dataWindow", 11);
  put("box2i", 6);
  const int32_t size = 16, box[4] = {0, 0, 10, 3};
  put(&size, 4);
  put(box, 16);
  put("", 1);
  Result<image::ImageHeader> e = image::parseImageHeader(exr, "x.exr");
  REQUIRE(e.ok());
  CHECK(e.value().width == 11);
  CHECK(e.value().height == 4);
  for (size_t n = 0; n + 1 < exr.size(); ++n) CHECK_FALSE(image::parseImageHeader(std::span(exr).first(n), "x.exr").ok());
}

TEST_CASE("the writer refuses to overwrite a folder that is not btfx output and leaves nothing on failure") {
  const fs::path dir = scratch("foreign");
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine";
  CHECK_THROWS_WITH_AS(CaptureWriter(dir, smallRig(8, 8)), doctest::Contains("it is not btfx output"), Failure);
  CHECK(fs::exists(dir / "notes.txt"));

  const fs::path unfinished = scratch("unfinished");
  {
    CaptureWriter writer(unfinished, smallRig(8, 8));
    writer.writeBackground(0, cv::Mat(8, 8, CV_8UC3, cv::Scalar(0)));
    CHECK_THROWS_AS(writer.writeImage({0, 1, 0, 1}, cv::Mat(8, 8, CV_8UC3)), Failure); // listed missing
    CHECK_THROWS_AS(writer.commit(), Failure);                                          // images unwritten
  }
  CHECK_FALSE(fs::exists(unfinished));
  for (const auto& e : fs::directory_iterator(unfinished.parent_path()))
    CHECK_MESSAGE(e.path().filename().string().rfind("unfinished", 0) != 0, e.path().string());
}

TEST_CASE("rig.json: every field is required, and every truncation is an error naming the file") {
  const nlohmann::json good = rigToJson(smallRig(8, 8));
  // Remove each object member in turn, at any depth: the reader names the removed field's path.
  std::vector<std::pair<nlohmann::json::json_pointer, std::string>> members;
  std::function<void(const nlohmann::json&, const nlohmann::json::json_pointer&, const std::string&)> walk =
      [&](const nlohmann::json& j, const nlohmann::json::json_pointer& at, const std::string& path) {
        if (j.is_object())
          for (auto it = j.begin(); it != j.end(); ++it) {
            const std::string child = path.empty() ? it.key() : path + "." + it.key();
            members.emplace_back(at / it.key(), child);
            walk(it.value(), at / it.key(), child);
          }
        if (j.is_array())
          for (size_t i = 0; i < j.size(); ++i) walk(j[i], at / i, path + "[" + std::to_string(i) + "]");
      };
  walk(good, nlohmann::json::json_pointer(), "");
  CHECK(members.size() > 15);
  for (const auto& [pointer, path] : members) {
    nlohmann::json j = good;
    j[pointer.parent_pointer()].erase(pointer.back());
    CAPTURE(path);
    try {
      rigFromJson(j, "rig.json");
      FAIL("accepted without " << path);
    } catch (const Failure& f) {
      CHECK(f.error().kind == ErrorKind::Input);
      CHECK(f.error().file == "rig.json");
      CHECK(f.error().field == path);
      CHECK(f.error().message == "missing field");
    }
  }
  // Every prefix of the file either fails to parse or fails validation; none crashes or is accepted.
  const fs::path dir = scratch("prefixes");
  fs::create_directories(dir);
  const std::string text = good.dump();
  for (size_t n = 0; n < text.size(); n += 13) {
    std::ofstream(dir / "rig.json") << text.substr(0, n);
    Result<Rig> r = readRigFile(dir / "rig.json");
    CHECK_FALSE(r.ok());
    if (!r.ok()) CHECK(contains(r.error().describe(), "rig.json"));
  }
}

TEST_CASE("16-bit PNG and linear EXR images are accepted and decoded to linear RGB") {
  const fs::path dir = writeTinyCapture("depths");
  fs::remove(dir / "images" / "a01_b01_g01_d01.png");
  REQUIRE(cv::imwrite((dir / "images" / "a01_b01_g01_d01.exr").string(), cv::Mat(8, 8, CV_32FC3, cv::Scalar(0.5, 0.25, 2.0))));
  fs::remove(dir / "images" / "a02_b00_g03_d02.png");
  REQUIRE(cv::imwrite((dir / "images" / "a02_b00_g03_d02.png").string(), cv::Mat(8, 8, CV_16UC3, cv::Scalar(65535, 0, 32768))));
  Result<CaptureSet> r = readCaptureSet(dir);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().describe()));
  const cv::Mat exr = loadCaptureImage(r.value(), {1, 1, 1, 1}).take();
  CHECK(exr.at<cv::Vec3f>(2, 2)[0] == doctest::Approx(0.5));
  CHECK(exr.at<cv::Vec3f>(2, 2)[2] == doctest::Approx(2.0)); // linear: not clipped
  const cv::Mat png16 = loadCaptureImage(r.value(), {2, 0, 3, 2}).take();
  CHECK(png16.at<cv::Vec3f>(0, 0)[0] == doctest::Approx(1.0));
  CHECK(png16.at<cv::Vec3f>(0, 0)[2] == doctest::Approx(0.2140).epsilon(0.01)); // sRGB 0.5
  // An EXR of the wrong size is caught from its header.
  REQUIRE(cv::imwrite((dir / "images" / "a01_b01_g01_d01.exr").string(), cv::Mat(3, 8, CV_32FC3, cv::Scalar(0))));
  CHECK(contains(readError(dir), "a01_b01_g01_d01.exr: image is 8x3"));
  // Both a PNG and an EXR for one slot.
  REQUIRE(cv::imwrite((dir / "images" / "a01_b01_g01_d01.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(0))));
  CHECK(contains(readError(dir), "both a .png and an .exr"));
}

TEST_CASE("rig.json: unknown fields are ignored and named, at any depth; the writer's own fields are all known") {
  nlohmann::json j = rigToJson(smallRig(8, 8));
  CHECK(unknownRigFields(j).empty());
  j["operator"] = "me";
  j["cameras"][1]["lens"] = "50mm";
  j["turntable"]["speed"] = 1;
  j["lamps"][0]["watts"] = 60;
  CHECK_NOTHROW(rigFromJson(j, "rig.json"));
  CHECK(unknownRigFields(j) == std::vector<std::string>{"operator", "turntable.speed", "cameras[1].lens", "lamps[0].watts"});
}
