#include "engine/render/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btfx::engine {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

glm::dvec3 unit(const glm::dvec3& d) {
  const double n = glm::length(d);
  return n > 0 && std::isfinite(n) ? d / n : glm::dvec3(0, 0, 1);
}

} // namespace

double azimuthDegrees(const glm::dvec3& d) {
  const glm::dvec3 u = unit(d);
  double a = std::atan2(u.x, u.z) * kDegrees; // atan2(0, 0) is 0: the poles get azimuth 0
  if (a < 0) a += 360.0;
  return a >= 360.0 ? 0.0 : a;
}

double elevationDegrees(const glm::dvec3& d) { return std::asin(std::clamp(unit(d).y, -1.0, 1.0)) * kDegrees; }

std::array<LatticeSample, 3> latticeNeighbours(const DirectionLattice& lattice, const glm::dvec3& d) {
  const int n = lattice.azimuthCount, m = lattice.elevationCount;
  // Position in lattice units; elevation clamped to the sampled range.
  const double az = azimuthDegrees(d) / lattice.azimuthStep;
  const double el = std::clamp((elevationDegrees(d) - lattice.elevationStart) / lattice.elevationStep, 0.0, double(m - 1));
  const int i = int(std::floor(az));
  // On the top row the point lies on the upper edge of the lattice cell below it.
  const int j = m == 1 ? 0 : std::min(int(std::floor(el)), m - 2);
  const double ra = std::clamp(az - i, 0.0, 1.0);
  const double re = m == 1 ? 0.0 : std::clamp(el - j, 0.0, 1.0);
  const int j1 = std::min(j + 1, m - 1);
  auto wrap = [n](int a) { return ((a % n) + n) % n; };
  if (ra + re <= 1.0)
    return {LatticeSample{wrap(i), j, float(1.0 - ra - re)}, LatticeSample{wrap(i + 1), j, float(ra)},
            LatticeSample{wrap(i), j1, float(re)}};
  return {LatticeSample{wrap(i + 1), j1, float(ra + re - 1.0)}, LatticeSample{wrap(i + 1), j, float(1.0 - re)},
          LatticeSample{wrap(i), j1, float(1.0 - ra)}};
}

} // namespace btfx::engine
