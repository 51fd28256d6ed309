#include <doctest/doctest.h>

#include <algorithm>

#include "engine/render/mesh.h"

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
