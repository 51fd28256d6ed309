#include <doctest/doctest.h>

#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/rotation_fit.h"

using namespace btfx;

namespace {

double maxDifference(const glm::dmat3& a, const glm::dmat3& b) {
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

glm::dmat3 rotationAbout(glm::dvec3 axis, double radians) { return glm::dmat3(glm::rotate(glm::dmat4(1.0), radians, axis)); }

} // namespace

TEST_CASE("Arun's fit recovers known rotations") {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    const glm::dmat3 truth = rotationAbout(glm::normalize(glm::dvec3(g(rng), g(rng), g(rng))), 3.0 * g(rng));
    std::vector<glm::dvec3> before, after;
    for (int i = 0; i < 7; ++i) { // a normal and six edges, as at a vertex of valence 6
      const glm::dvec3 a(g(rng), g(rng), g(rng));
      before.push_back(a);
      after.push_back(truth * a * (0.5 + std::abs(g(rng)))); // edges stretch under deformation
    }
    const engine::RotationFit fit = engine::fitRotation(before, after);
    CHECK(fit.determined);
    CHECK(fit.pairsUsed == 7);
    CHECK(maxDifference(fit.rotation, truth) < 1e-9);
  }
}

TEST_CASE("the reflection case gives a proper rotation") {
  // The after-set is the before-set mirrored in z: the unconstrained least-squares fit is the
  // reflection diag(1, 1, -1); the corrected fit must be a rotation (det +1, orthonormal) and fit at
  // least as well as the identity and the half turns, the obvious candidate rotations.
  const std::vector<glm::dvec3> before = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0.2}};
  std::vector<glm::dvec3> after;
  for (const auto& a : before) after.push_back({a.x, a.y, -a.z});
  const engine::RotationFit fit = engine::fitRotation(before, after);
  CHECK(glm::determinant(fit.rotation) == doctest::Approx(1.0));
  CHECK(maxDifference(glm::transpose(fit.rotation) * fit.rotation, glm::dmat3(1.0)) < 1e-12);
  auto objective = [&](const glm::dmat3& r) {
    double e = 0;
    for (size_t i = 0; i < before.size(); ++i) {
      const glm::dvec3 d = glm::normalize(after[i]) - r * glm::normalize(before[i]);
      e += glm::dot(d, d);
    }
    return e;
  };
  const double best = objective(fit.rotation);
  CHECK(best <= objective(glm::dmat3(1.0)) + 1e-12);
  for (glm::dvec3 axis : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)})
    CHECK(best <= objective(rotationAbout(axis, 3.14159265358979)) + 1e-12);
}

TEST_CASE("degenerate edges are skipped, and too few directions are reported") {
  const glm::dmat3 truth = rotationAbout({0, 0, 1}, 0.7);
  std::vector<glm::dvec3> before = {{1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}};
  std::vector<glm::dvec3> after = {truth * before[0], truth * before[1], {1, 2, 3}, truth * before[3]};
  const engine::RotationFit fit = engine::fitRotation(before, after);
  CHECK(fit.pairsUsed == 3);
  CHECK(maxDifference(fit.rotation, truth) < 1e-12);

  const std::vector<glm::dvec3> one = {{1, 0, 0}};
  const std::vector<glm::dvec3> oneAfter = {{0, 1, 0}};
  CHECK_FALSE(engine::fitRotation(one, oneAfter).determined);
  const engine::RotationFit none = engine::fitRotation(std::span<const glm::dvec3>(), std::span<const glm::dvec3>());
  CHECK_FALSE(none.determined);
  CHECK(maxDifference(none.rotation, glm::dmat3(1.0)) == 0);
}
