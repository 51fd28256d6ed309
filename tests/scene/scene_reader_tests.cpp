// Scene files version 2 (scene/scene.h): what reads, and every bad key or value an Input error naming
// the file and the key's path; version 1 still reads.
#include <doctest/doctest.h>

#include <unistd.h>

#include <fstream>

#include "scene/scene.h"
#include "support/test_data.h"

using namespace btfx;
namespace fs = std::filesystem;

namespace {

const fs::path& dir() {
  // One folder a process: ctest runs each test case as its own process, two at a time, and a shared
  // folder would be emptied by one while the other writes into it.
  static const fs::path d = test::freshDir(("scene_reader-" + std::to_string(::getpid())).c_str());
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p) << text;
  return p;
}

// A valid scene with `extra` spliced in at the top level (a leading comma included by the caller).
std::string sceneText(const std::string& objects = R"("objects": [{"name": "box", "model": "m.btfm"}])", const std::string& extra = "") {
  return R"({"version": 2, "image_size": [64, 48],
             "cameras": [{"name": "main", "look_at": {"eye": [0, 0, 3], "target": [0, 0, 0]}}],
             "lights": [{"direction": [0, 1, 0]}], )" +
         objects + extra + "}";
}

// The error readScene gives for `text`: file and field as described.
Error errorOf(const std::string& text) {
  const fs::path p = write("bad.json", text);
  try {
    (void)scene::readScene(p);
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().file == p.string());
    return f.error();
  }
  FAIL("readScene accepted: " << text);
  return {};
}

} // namespace

TEST_CASE("a version 2 scene reads: cameras, lights, objects, meshes and keyed tracks") {
  write("m.btfm", "not read by the scene reader");
  const fs::path p = write("good.json", R"({
    "version": 2, "image_size": [320, 200], "background": [0.1, 0.2, 0.3, 0], "ambient": [0.05, 0.05, 0.05],
    "cameras": [{"name": "orbit", "orbit": {"target": [0, 0.5, 0], "radius": 4, "elevation_deg": 20,
                 "azimuth_deg": {"keys": [[0, 0], [2, 180]]}, "fov_y_deg": 35}},
                {"name": "front", "look_at": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0]}}],
    "lights": [{"azimuth_deg": 90, "elevation_deg": 0, "color": [1, 0.5, 0.25], "intensity": {"keys": [[0, 1], [1, 3]]}}],
    "objects": [{"name": "box", "model": "m.btfm", "translation": [1, 0, 0], "rotation_deg": [0, 90, 0], "scale": 2,
                 "turntable_deg": {"keys": [[0, 0], [4, 360]]}},
                {"name": "bear", "model": "m.btfm", "squash": {"keys": [[0, 0], [5, 0.5]]}, "bend_deg_per_unit": 10}],
    "meshes": [{"name": "floor", "primitive": {"plane": [10, 10]}, "material": {"base_color": [0.5, 0.5, 0.5], "roughness": 0.8}}],
    "animation": {"fps": 30}
  })");
  const scene::Scene s = scene::readScene(p);
  CHECK(s.version == 2);
  CHECK(s.width == 320);
  CHECK(s.background[3] == 0.0f);
  REQUIRE(s.cameras.size() == 2);
  REQUIRE(s.camera("front") != nullptr);
  CHECK(s.camera("nobody") == nullptr);
  CHECK(s.length() == doctest::Approx(5.0)); // the squash's last key
  CHECK(s.objects[1].squash.at(2.5) == doctest::Approx(0.25));
  CHECK(s.objects[1].bendDegPerUnit.at(0) == 10.0);
  CHECK(s.objects[1].analyticDeformation());
  CHECK(!s.objects[0].analyticDeformation());
  // The orbit at t = 1 is at azimuth 90: on +x of its target.
  const engine::Camera c = s.cameras[0].at(1.0, s.width, s.height);
  CHECK(c.position().x > 3.5);
  CHECK(std::abs(c.position().z) < 1e-9);
  CHECK(s.lights[0].radianceAt(0.5).x == doctest::Approx(2.0));
  CHECK(s.lights[0].directionAt(0).x == doctest::Approx(1.0));
  // The object's transform: turned 90 about y, scaled 2, moved +1 in x; its turntable half way at t = 2.
  const glm::dmat4 m = s.objects[0].objectToWorld(2.0);
  const glm::dvec4 x = m * glm::dvec4(1, 0, 0, 1); // turntable 180: -x; then rotation 90 about y: +z; scale 2
  CHECK(x.x == doctest::Approx(1.0));
  CHECK(x.z == doctest::Approx(2.0));
  CHECK(s.objects[0].model == dir() / "m.btfm");
  CHECK(s.meshes[0].primitive == scene::MeshObjectDesc::Primitive::Plane);
}

TEST_CASE("an object may name several models: the first is drawn, all are kept for the viewer") {
  write("m.btfm", "not read by the scene reader");
  write("m_svd.btfm", "not read either");
  const scene::Scene s = scene::readScene(write("models.json", sceneText(R"("objects": [{"model": ["m.btfm", "m_svd.btfm"]}])")));
  REQUIRE(s.objects.size() == 1);
  REQUIRE(s.objects[0].models.size() == 2);
  CHECK(s.objects[0].model == s.objects[0].models[0]);
  CHECK(s.objects[0].models[1].filename() == "m_svd.btfm");
  const scene::Scene one = scene::readScene(write("one.json", sceneText()));
  CHECK(one.objects[0].models.size() == 1);
}

TEST_CASE("a version 1 scene (a truth view) still reads") {
  const fs::path p = write("v1.json", R"({"camera": {"K": [100, 0, 31.5, 0, 100, 23.5, 0, 0, 1],
    "world_to_camera": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 3, 0, 0, 0, 1], "image_size": [64, 48]},
    "turntable_deg": 30, "light": {"direction": [0, 1, 0]}})");
  const scene::Scene s = scene::readScene(p);
  CHECK(s.version == 1);
  CHECK(s.width == 64);
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].model.empty());
  CHECK(s.objects[0].turntableDeg.at(0) == 30);
}

TEST_CASE("bad scenes are input errors naming the file and the key") {
  write("m.btfm", "x");
  SUBCASE("an unknown key, with the near miss suggested") {
    const Error e = errorOf(sceneText(R"("objects": [{"model": "m.btfm", "turntable_dg": 3}])"));
    CHECK(e.field == "objects[0].turntable_dg");
    CHECK(e.message.find("did you mean \"turntable_deg\"") != std::string::npos);
  }
  SUBCASE("a key given twice") {
    const Error e = errorOf(sceneText(R"("objects": [{"model": "m.btfm", "scale": 1, "scale": 2}])"));
    CHECK(e.field == "scale");
    CHECK(e.message.find("twice") != std::string::npos);
  }
  SUBCASE("a wrong type") {
    CHECK(errorOf(sceneText(R"("objects": [{"model": "m.btfm", "scale": "big"}])")).field == "objects[0].scale");
  }
  SUBCASE("a missing file, relative to the scene file") {
    const Error e = errorOf(sceneText(R"("objects": [{"model": "nowhere.btfm"}])"));
    CHECK(e.field == "objects[0].model");
    CHECK(e.message.find((dir() / "nowhere.btfm").string()) != std::string::npos);
  }
  SUBCASE("a base-colour texture: missing, not an image, or on a mesh file without texture coordinates") {
    const Error missing = errorOf(sceneText(R"("meshes": [{"primitive": {"sphere": 1}, "material": {"base_color_texture": "no.png"}}])"));
    CHECK(missing.field == "meshes[0].material.base_color_texture");
    CHECK(missing.message.find((dir() / "no.png").string()) != std::string::npos);
    write("t.jpg", "x");
    CHECK(errorOf(sceneText(R"("meshes": [{"primitive": {"sphere": 1}, "material": {"base_color_texture": "t.jpg"}}])")).field ==
          "meshes[0].material.base_color_texture");
    write("t.png", "x");
    write("mesh.ply", "x");
    const Error ply = errorOf(sceneText(R"("meshes": [{"file": "mesh.ply", "material": {"base_color_texture": "t.png"}}])"));
    CHECK(ply.field == "meshes[0].material.base_color_texture");
    CHECK(ply.message.find("texture coordinates") != std::string::npos);
  }
  SUBCASE("a list of models: empty, or with a missing file (named by its index)") {
    CHECK(errorOf(sceneText(R"("objects": [{"model": []}])")).field == "objects[0].model");
    const Error e = errorOf(sceneText(R"("objects": [{"model": ["m.btfm", "nowhere.btfm"]}])"));
    CHECK(e.field == "objects[0].model[1]");
    CHECK(e.message.find("nowhere.btfm") != std::string::npos);
  }
  SUBCASE("absurd numbers: a translation, a turntable angle, a focal length") {
    CHECK(errorOf(sceneText(R"("objects": [{"model": "m.btfm", "translation": [1e308, 0, 0]}])")).field == "objects[0].translation[0]");
    CHECK(errorOf(sceneText(R"("objects": [{"model": "m.btfm", "turntable_deg": 1e300}])")).field == "objects[0].turntable_deg");
    const Error k = errorOf(R"({"version": 2, "cameras": [{"K": [1e308, 0, 1, 0, 1, 1, 0, 0, 1],
        "world_to_camera": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}], "meshes": [{"primitive": {"sphere": 1}}]})");
    CHECK(k.field == "cameras[0].K[0]");
  }
  SUBCASE("deformations out of range, or an analytic one with a deformed mesh") {
    CHECK(errorOf(sceneText(R"("objects": [{"model": "m.btfm", "squash": 0.95}])")).field == "objects[0].squash");
    CHECK(errorOf(sceneText(R"("objects": [{"model": "m.btfm", "bend_deg_per_unit": {"keys": [[0, 0], [1, 1e9]]}}])")).field ==
          "objects[0].bend_deg_per_unit.keys[1][1]");
    write("d.ply", "x");
    const Error e = errorOf(sceneText(R"("objects": [{"model": "m.btfm", "squash": 0.2, "deformed_mesh": "d.ply"}])"));
    CHECK(e.field == "objects[0].deformed_mesh");
    CHECK(e.message.find("squash") != std::string::npos);
  }
  SUBCASE("a camera in two forms, or none") {
    CHECK(errorOf(R"({"version": 2, "cameras": [{"look_at": {"eye": [0, 0, 1], "target": [0, 0, 0]}, "orbit": {"radius": 1}}],
                     "meshes": [{"primitive": {"sphere": 1}}]})").field == "cameras[0]");
    CHECK(errorOf(R"({"version": 2, "cameras": [], "meshes": [{"primitive": {"sphere": 1}}]})").field == "cameras");
  }
  SUBCASE("the eye at the target") {
    CHECK(errorOf(R"({"version": 2, "cameras": [{"look_at": {"eye": [1, 1, 1], "target": [1, 1, 1]}}],
                     "meshes": [{"primitive": {"sphere": 1}}]})").field == "cameras[0].look_at.target");
  }
  SUBCASE("key times that do not increase") {
    CHECK(errorOf(sceneText(R"("objects": [{"model": "m.btfm", "turntable_deg": {"keys": [[1, 0], [1, 90]]}}])")).field ==
          "objects[0].turntable_deg.keys[1][0]");
  }
  SUBCASE("two entries of one name") {
    CHECK(errorOf(sceneText(R"("objects": [{"name": "a", "model": "m.btfm"}], "meshes": [{"name": "a", "primitive": {"sphere": 1}}])"))
              .field == "meshes[0].name");
  }
  SUBCASE("a scene that draws nothing, an unknown version") {
    CHECK(errorOf(sceneText(R"("meshes": [])")).field == "(top level)");
    CHECK(errorOf(R"({"version": 3})").field == "version");
  }
  SUBCASE("a light pointing nowhere; a base colour beyond 1") {
    CHECK(errorOf(sceneText(R"("objects": [{"model": "m.btfm"}])").replace(sceneText().find("[0, 1, 0]"), 9, "[0, 0, 0]")).field ==
          "lights[0].direction");
    CHECK(errorOf(sceneText(R"("meshes": [{"primitive": {"box": [1, 1, 1]}, "material": {"base_color": [2, 0, 0]}}])")).field ==
          "meshes[0].material.base_color[0]");
  }
}
