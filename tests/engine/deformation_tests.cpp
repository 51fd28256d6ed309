#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include <glm/gtc/matrix_transform.hpp>

#include "base/error.h"
#include "engine/render/deformation.h"
#include "engine/render/mesh.h"

using namespace btfx;

namespace {

// The shape of a model's mesh: positions and indices, one vertex a point (the drawn sphere's copies
// along its texture seam and at its poles welded), so that every vertex has neighbours all round.
format::Mesh sphereMesh() {
  const format::Mesh drawn = engine::makeSphere(1.0f, 12, 6);
  format::Mesh m;
  std::vector<uint32_t> welded(drawn.vertexCount());
  for (uint32_t v = 0; v < drawn.vertexCount(); ++v) {
    const glm::vec3 p(drawn.positions[3 * v], drawn.positions[3 * v + 1], drawn.positions[3 * v + 2]);
    uint32_t w = 0;
    while (w < m.vertexCount() && glm::length(glm::vec3(m.positions[3 * w], m.positions[3 * w + 1], m.positions[3 * w + 2]) - p) > 1e-5f) ++w;
    if (w == m.vertexCount()) m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
    welded[v] = w;
  }
  for (const uint32_t i : drawn.indices) m.indices.push_back(welded[i]);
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

namespace {

// The volume a closed triangle mesh encloses (divergence theorem), and its lowest y.
double enclosedVolume(const format::Mesh& mesh, std::span<const float> p) {
  double v = 0;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    glm::dvec3 c[3];
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = mesh.indices[3 * t + size_t(k)];
      c[k] = glm::dvec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    }
    v += glm::dot(c[0], glm::cross(c[1], c[2])) / 6.0;
  }
  return std::abs(v);
}

double lowest(std::span<const float> p) {
  double y = 1e300;
  for (size_t i = 1; i < p.size(); i += 3) y = std::min(y, double(p[i]));
  return y;
}

} // namespace

TEST_CASE("a squash keeps the volume and the base, and a squash of 1 or more is refused") {
  const format::Mesh mesh = engine::makeSphere(1.0f, 48, 24);
  engine::Deformation d;
  d.squash = 0.4;
  const std::vector<float> squashed = engine::deformPositions(mesh.positions, d);
  CHECK(enclosedVolume(mesh, squashed) == doctest::Approx(enclosedVolume(mesh, mesh.positions)).epsilon(1e-4));
  CHECK(lowest(squashed) == doctest::Approx(lowest(mesh.positions)).epsilon(1e-6));
  double top = -1e300;
  for (size_t i = 1; i < squashed.size(); i += 3) top = std::max(top, double(squashed[i]));
  CHECK(top - lowest(squashed) == doctest::Approx(0.6 * 2.0).epsilon(1e-5)); // the height x (1 - squash)
  d.squash = 1.0;
  CHECK_THROWS_AS(engine::deformPositions(mesh.positions, d), Failure);
  CHECK(engine::deformPositions(mesh.positions, engine::Deformation{}) == mesh.positions);
}

TEST_CASE("a bend turns each vertex's up direction toward +x by the bend at its height above the base") {
  const format::Mesh mesh = sphereMesh();
  engine::Deformation d;
  d.bendDegPerUnit = 30.0;
  const std::vector<float> bent = engine::deformPositions(mesh.positions, d);
  const std::vector<glm::dmat3> rotations = engine::vertexRotations(mesh, bent);
  CHECK(lowest(bent) == doctest::Approx(lowest(mesh.positions)).epsilon(1e-6)); // the bottom vertex stays
  const double base = lowest(mesh.positions);
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    const double h = mesh.positions[3 * v + 1] - base;
    if (h < 0.3 || h > 1.7) continue; // the rings at the poles: their local frames are dominated by the shear
    // Away from the bend's axis line the surface is also stretched along the arc (by 1 - k x), which
    // the fitted rotation absorbs in part: check the vertices near x = 0.
    if (std::abs(mesh.positions[3 * v]) > 0.3) continue;
    const glm::dvec3 up = rotations[v] * glm::dvec3(0, 1, 0);
    const double angle = std::atan2(up.x, up.y) * 180.0 / std::numbers::pi;
    CAPTURE(h);
    CHECK(std::abs(angle - 30.0 * h) < 3.0);
    CHECK(std::abs(up.z) < 0.05);
  }
  // A vertex on the bend's axis line (x = 0) keeps its distance along the arc: its height h goes to
  // the chord of an arc of length h and radius 1 / k.
  const double k = 30.0 * std::numbers::pi / 180.0;
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    if (std::abs(mesh.positions[3 * v]) > 1e-6) continue;
    const double h = mesh.positions[3 * v + 1] - base;
    const double chord = std::hypot(bent[3 * v], bent[3 * v + 1] - base);
    CHECK(chord == doctest::Approx(2.0 / k * std::sin(k * h / 2.0)).epsilon(1e-5));
  }
}
