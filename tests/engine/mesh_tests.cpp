#include <doctest/doctest.h>

#include <algorithm>
#include <functional>

#include "engine/render/mesh.h"
#include "engine/render/mesh_lod.h"

using namespace btfx;

namespace {

// Every triangle's geometric normal agrees with its vertices' normals: the winding is outward.
void checkOutward(const engine::Mesh& m) {
  REQUIRE(m.indices.size() % 3 == 0);
  size_t inward = 0;
  const std::vector<gpu::MeshVertex> vertices = engine::meshVertices(m);
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const auto& a = vertices[m.indices[i]];
    const auto& b = vertices[m.indices[i + 1]];
    const auto& c = vertices[m.indices[i + 2]];
    const glm::vec3 n = glm::cross(glm::vec3(b.position - a.position), glm::vec3(c.position - a.position));
    REQUIRE(glm::length(n) > 1e-6f); // no degenerate triangles, not even at the poles
    if (glm::dot(n, glm::vec3(a.normal + b.normal + c.normal)) <= 0) ++inward;
  }
  CHECK(inward == 0);
}

} // namespace

TEST_CASE("primitives wind counter-clockwise seen from outside") {
  checkOutward(engine::makeTorus(1.0f, 0.4f, 16, 8));
  checkOutward(engine::makeSphere(1.0f, 16, 8));
  CHECK(engine::makeTorus(1.0f, 0.4f, 16, 8).indices.size() == 16 * 8 * 6);
}

TEST_CASE("primitives carry texture coordinates: one pair a vertex in [0, 1], every vertex in a triangle") {
  for (const engine::Mesh& m : {engine::makeTorus(1.0f, 0.4f, 16, 8), engine::makeSphere(1.0f, 16, 8), engine::makeBox(1, 2, 3),
                                engine::makePlane(2, 1)}) {
    REQUIRE(m.texcoords.size() == 2 * m.vertexCount());
    CHECK(format::meshProblem(m).empty());
    for (const float t : m.texcoords) CHECK((t >= 0.0f && t <= 1.0f));
    std::vector<bool> used(m.vertexCount(), false);
    for (const uint32_t i : m.indices) used[i] = true;
    CHECK(std::count(used.begin(), used.end(), false) == 0);
    // The texture wraps once: some vertex at u = 0 and some at u = 1 (the seam's two copies).
    float lo = 1, hi = 0;
    for (size_t v = 0; v < m.vertexCount(); ++v) lo = std::min(lo, m.texcoords[2 * v]), hi = std::max(hi, m.texcoords[2 * v]);
    CHECK(lo == doctest::Approx(0.0).epsilon(0.05));
    CHECK(hi == doctest::Approx(1.0).epsilon(0.05));
  }
}

namespace {

// The largest gap between `level`'s triangles and the surface `depth` measures (how far inside it a point
// lies), over a grid of points on each triangle.
double measuredGap(const engine::Mesh& m, const std::function<double(glm::dvec3)>& depth) {
  double worst = 0;
  const auto corner = [&](uint32_t i) { return glm::dvec3(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]); };
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a = corner(m.indices[t]), b = corner(m.indices[t + 1]), c = corner(m.indices[t + 2]);
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; i + j <= 8; ++j) worst = std::max(worst, depth(a + (b - a) * (i / 8.0) + (c - a) * (j / 8.0)));
  }
  return worst;
}

void checkLevels(const std::vector<engine::MeshLevel>& levels, const std::function<double(glm::dvec3)>& depth) {
  REQUIRE(levels.size() >= 5);
  for (size_t i = 0; i < levels.size(); ++i) {
    checkOutward(levels[i].mesh);
    if (i > 0) {
      CHECK(levels[i].mesh.triangleCount() < levels[i - 1].mesh.triangleCount());
      CHECK(levels[i].chordError > levels[i - 1].chordError);
    }
    // The chord error bounds the real gap, and closely: it is what the outline can be off by.
    const double gap = measuredGap(levels[i].mesh, depth);
    CHECK(gap <= levels[i].chordError * 1.001);
    CHECK(gap >= levels[i].chordError * 0.7);
  }
}

} // namespace

TEST_CASE("levels of detail: coarser levels have fewer triangles, and their chord error bounds the gap to the surface") {
  checkLevels(engine::sphereLevels(0.8f), [](glm::dvec3 p) { return 0.8 - glm::length(p); });
  checkLevels(engine::torusLevels(1.0f, 0.3f), [](glm::dvec3 p) {
    return 0.3 - glm::length(glm::dvec2(glm::length(glm::dvec2(p.x, p.z)) - 1.0, p.y));
  });
  CHECK(engine::singleLevel(engine::makeBox(1, 1, 1)).front().chordError == 0.0);
}

TEST_CASE("levels of detail: the coarsest level within the tolerance at the mesh's size on screen") {
  const std::vector<double> errors{0.001, 0.002, 0.004};
  CHECK(engine::coarsestLevelWithin(errors, 300.0) == 1);      // 0.3, 0.6, 1.2 pixels
  CHECK(engine::coarsestLevelWithin(errors, 300.0, 2.0) == 2); // a looser tolerance
  CHECK(engine::coarsestLevelWithin(errors, 5000.0) == 0);     // none within: the finest
  CHECK(engine::coarsestLevelWithin(errors, 10.0) == 2);       // far away: the coarsest
}
