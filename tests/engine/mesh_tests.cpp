#include <doctest/doctest.h>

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
