#include "bench/orbit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btfx::bench {

glm::dvec3 orbitDirection(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * std::numbers::pi / 180, e = elevationDeg * std::numbers::pi / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

Orbit::Orbit(const format::Mesh& mesh) {
  glm::dvec3 lo(1e30), hi(-1e30);
  for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
    const glm::dvec3 p(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  centre = 0.5 * (lo + hi);
  radius = std::max(1e-6, 0.5 * glm::length(hi - lo));
  distance = 1.05 * radius / std::sin(0.5 * fov * std::numbers::pi / 180);
}

engine::BtfView Orbit::view(double azimuth, double elevation, int width, int height) const {
  engine::BtfView v;
  v.camera = engine::lookAtCamera(centre + distance * orbitDirection(azimuth, elevation), centre, {0, 1, 0}, fov, width, height);
  v.camera.nearPlane = std::max(1e-3 * distance, distance - 1.5 * radius);
  v.camera.farPlane = distance + 1.5 * radius;
  v.lightDirection = orbitDirection(60, 40);
  return v;
}

} // namespace btfx::bench
