#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "engine/render/sampling.h"

using namespace btfx;

namespace {

glm::dvec3 direction(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * std::numbers::pi / 180, e = elevationDeg * std::numbers::pi / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

// The weighted mean of the samples' lattice positions, with azimuth unwrapped near `azimuthDeg`.
glm::dvec2 reconstruct(const engine::DirectionLattice& l, const std::array<engine::LatticeSample, 3>& s, double azimuthDeg) {
  glm::dvec2 p(0);
  for (const auto& x : s) {
    double a = x.azimuth * l.azimuthStep;
    while (a - azimuthDeg > 180) a -= 360;
    while (azimuthDeg - a > 180) a += 360;
    p += double(x.weight) * glm::dvec2(a, l.elevationStart + x.elevation * l.elevationStep);
  }
  return p;
}

} // namespace

TEST_CASE("azimuth and elevation follow the capture format's definitions") {
  CHECK(engine::azimuthDegrees({0, 0, 1}) == doctest::Approx(0));
  CHECK(engine::azimuthDegrees({1, 0, 0}) == doctest::Approx(90));
  CHECK(engine::azimuthDegrees({0, 0, -1}) == doctest::Approx(180));
  CHECK(engine::azimuthDegrees({-1, 0, 0}) == doctest::Approx(270));
  CHECK(engine::elevationDegrees({0, 2, 0}) == doctest::Approx(90));
  CHECK(engine::elevationDegrees({1, -1, 0}) == doctest::Approx(-45));
}

TEST_CASE("lattice neighbours: weights are barycentric and reproduce the direction") {
  const engine::DirectionLattice views{12, 30, 3, 0, 30}; // the paper's views: elevations 0, 30, 60
  SUBCASE("on a lattice point the sample has weight 1") {
    const auto s = engine::latticeNeighbours(views, direction(60, 30));
    CHECK(s[0].azimuth == 2);
    CHECK(s[0].elevation == 1);
    CHECK(s[0].weight == doctest::Approx(1));
  }
  SUBCASE("the fractions are remainders over the interval (the printed formula omits the division)") {
    const auto s = engine::latticeNeighbours(views, direction(37.5, 6)); // r_az = 0.25, r_el = 0.2
    CHECK(s[0].weight == doctest::Approx(0.55));
    CHECK(s[1].azimuth == 2);
    CHECK(s[1].weight == doctest::Approx(0.25));
    CHECK(s[2].elevation == 1);
    CHECK(s[2].weight == doctest::Approx(0.2));
  }
  SUBCASE("random directions inside the sampled range are reproduced as weighted means") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> az(0, 360), el(0, 60);
    for (int k = 0; k < 1000; ++k) {
      const double a = az(rng), e = el(rng);
      const auto s = engine::latticeNeighbours(views, direction(a, e));
      double sum = 0;
      for (const auto& x : s) {
        CHECK(x.weight >= -1e-6f);
        CHECK(x.weight <= 1 + 1e-6f);
        CHECK(x.azimuth >= 0);
        CHECK(x.azimuth < 12);
        CHECK(x.elevation >= 0);
        CHECK(x.elevation < 3);
        sum += x.weight;
      }
      CHECK(sum == doctest::Approx(1).epsilon(1e-6));
      const glm::dvec2 p = reconstruct(views, s, a);
      CHECK(p.x == doctest::Approx(a).epsilon(1e-5));
      CHECK(p.y == doctest::Approx(e).epsilon(1e-5));
    }
  }
  SUBCASE("azimuth wraps at 360 degrees") {
    const auto s = engine::latticeNeighbours(views, direction(350, 0));
    CHECK(s[0].azimuth == 11);
    CHECK(s[1].azimuth == 0);
    CHECK(s[1].weight == doctest::Approx(2.0 / 3.0));
  }
  SUBCASE("elevations outside the sampled range are clamped") {
    const auto below = engine::latticeNeighbours(views, direction(0, -40));
    CHECK(below[0].elevation == 0);
    CHECK(below[0].weight == doctest::Approx(1));
    const auto above = engine::latticeNeighbours(views, direction(0, 80));
    float top = 0;
    for (const auto& x : above)
      if (x.elevation == 2) top += x.weight;
    CHECK(top == doctest::Approx(1));
  }
  SUBCASE("the poles and degenerate vectors give finite weights") {
    const engine::DirectionLattice lights{12, 30, 6, -60, 30};
    for (glm::dvec3 d : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 0), glm::dvec3(1e-300, 1, 0)}) {
      const auto s = engine::latticeNeighbours(lights, d);
      double sum = 0;
      for (const auto& x : s) {
        CHECK(std::isfinite(x.weight));
        sum += x.weight;
      }
      CHECK(sum == doctest::Approx(1));
    }
  }
}
