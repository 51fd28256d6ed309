#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "base/error.h"
#include "engine/render/deformation.h"
#include "engine/render/mesh.h"

using namespace btfx;

namespace {

format::Mesh sphereMesh() {
  format::Mesh m = engine::makeSphere(1.0f, 12, 6);
  m.normals.clear(); // the shape of a model's mesh: positions and indices
  return m;
}

double maxDifference(const glm::dmat3& a, const glm::dmat3& b) {
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

} // namespace

TEST_CASE("a rigidly turned mesh gives every vertex that rotation") {
  const format::Mesh mesh = sphereMesh();
  const glm::dmat3 r = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.9, glm::normalize(glm::dvec3(1, 2, -0.5))));
  std::vector<float> turned(mesh.positions.size());
  for (size_t i = 0; i < turned.size(); i += 3) {
    const glm::dvec3 p = r * glm::dvec3(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
    turned[i] = float(p.x), turned[i + 1] = float(p.y), turned[i + 2] = float(p.z);
  }
  const std::vector<glm::dmat3> rotations = engine::vertexRotations(mesh, turned);
  REQUIRE(rotations.size() == mesh.vertexCount());
  double worst = 0;
  for (const glm::dmat3& x : rotations) worst = std::max(worst, maxDifference(x, r));
  CHECK(worst < 1e-5); // float positions
}

TEST_CASE("a twist turns each vertex by the twist at its height") {
  const format::Mesh mesh = sphereMesh();
  const std::vector<float> twisted = engine::twistPositions(mesh.positions, 10.0);
  const std::vector<glm::dmat3> rotations = engine::vertexRotations(mesh, twisted);
  // The rotation at height y is about the y axis by 10 y degrees, up to the shear the twist adds (which
  // grows with the twist rate and the radius): check the angle of the rotated x axis about y.
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    const double y = mesh.positions[3 * v + 1];
    if (std::abs(y) > 0.95) continue; // near the poles the local frame is dominated by shear
    const glm::dvec3 x = rotations[v] * glm::dvec3(1, 0, 0);
    const double angle = std::atan2(-x.z, x.x) * 180.0 / std::numbers::pi;
    CAPTURE(y);
    CHECK(std::abs(angle - 10.0 * y) < 2.0);
  }
  CHECK_THROWS_AS(engine::vertexRotations(mesh, std::vector<float>(3)), Failure);
}
