// glTF 2.0 meshes (scene/gltf_mesh.h): the shipped vase reads with its normals, texture coordinates and
// material (its base-colour texture a file beside it); a file whose indices or accessors point past what
// it holds, or whose texture is missing, is an input error naming the file and the part.
#include <doctest/doctest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "scene/gltf_mesh.h"
#include "support/test_data.h"

using namespace btfx;
namespace fs = std::filesystem;

namespace {

const fs::path kVase = fs::path(BTFX_SOURCE_DIR) / "scenes" / "assets" / "vase.gltf";

// The vase with `edit` applied to its JSON, written beside the test output; the error reading it.
Error errorAfter(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(kVase));
  edit(doc);
  const fs::path p = test::freshDir("gltf_bad") / "bad.gltf";
  std::ofstream(p) << doc.dump();
  try {
    (void)scene::readGltfMesh(p);
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().file == p.string());
    return f.error();
  }
  FAIL("a bad glTF file was read");
  return {};
}

} // namespace

TEST_CASE("the shipped glTF vase reads: triangles, unit normals, texture coordinates, its material") {
  const scene::GltfMesh g = scene::readGltfMesh(kVase);
  CHECK(g.mesh.vertexCount() == 10 * 33);
  CHECK(g.mesh.triangleCount() == 9 * 32 * 2);
  REQUIRE(g.mesh.normals.size() == g.mesh.positions.size());
  for (size_t v = 0; v < g.mesh.vertexCount(); v += 17) {
    const glm::vec3 n(g.mesh.normals[3 * v], g.mesh.normals[3 * v + 1], g.mesh.normals[3 * v + 2]);
    CHECK(glm::length(n) == doctest::Approx(1.0).epsilon(1e-4));
  }
  REQUIRE(g.mesh.texcoords.size() == 2 * g.mesh.vertexCount());
  // make_vase.py: u = i / 32 around, v = 1 - j / 9 up the profile (the image's top row at the rim).
  CHECK(g.mesh.texcoords[2 * (9 * 33 + 16)] == doctest::Approx(0.5));
  CHECK(g.mesh.texcoords[2 * (9 * 33 + 16) + 1] == doctest::Approx(0.0));
  CHECK(g.mesh.texcoords[2 * 0 + 1] == doctest::Approx(1.0));
  REQUIRE(g.material.has_value());
  CHECK(g.material->baseColor.z == doctest::Approx(1.0));
  CHECK(g.material->roughness == doctest::Approx(0.25));
  CHECK(g.material->baseColorTexture == kVase.parent_path() / "vase_glaze.png");
}

TEST_CASE("bad glTF files are input errors naming the part") {
  SUBCASE("an index beyond the vertices") {
    const Error e = errorAfter([](nlohmann::json& d) {
      for (const int a : {0, 1, 3}) d["accessors"][a]["count"] = 10;
    });
    CHECK(e.field == "meshes[0].primitives[0].indices");
  }
  SUBCASE("a texture whose image file is missing") {
    const Error e = errorAfter([](nlohmann::json& d) { d["images"][0]["uri"] = "no_such_glaze.png"; });
    CHECK(e.field == "images[0].uri");
  }
  SUBCASE("an embedded texture image") {
    const Error e = errorAfter([](nlohmann::json& d) { d["images"][0]["uri"] = "data:image/png;base64,AAAA"; });
    CHECK(e.field == "images[0]");
  }
  SUBCASE("texture coordinates for fewer vertices than positions") {
    const Error e = errorAfter([](nlohmann::json& d) { d["accessors"][3]["count"] = 10; });
    CHECK(e.field == "meshes[0].primitives[0]");
  }
  SUBCASE("an accessor past its buffer") {
    const Error e = errorAfter([](nlohmann::json& d) { d["accessors"][2]["count"] = 1000000; });
    CHECK(e.field.find("meshes[0].primitives[0]") == 0);
  }
  SUBCASE("not glTF at all") {
    const Error e = errorAfter([](nlohmann::json& d) { d = nlohmann::json{{"asset", 3}}; });
    CHECK(e.message.find("glTF") != std::string::npos);
  }
}
