#pragma once
// A camera orbiting a model's bounding sphere, filling the frame: the benchmarks' view of a model.
#include <glm/glm.hpp>

#include "engine/render/btf_view.h"
#include "format/mesh.h"

namespace btfx::bench {

// The unit direction at an azimuth (about +y, from +z toward +x) and an elevation, in degrees.
glm::dvec3 orbitDirection(double azimuthDeg, double elevationDeg);

struct Orbit {
  glm::dvec3 centre;
  double radius = 0, fov = 35, distance = 0;

  explicit Orbit(const format::Mesh& mesh);
  // The camera at (azimuth, elevation), the light from azimuth 60, elevation 40.
  engine::BtfView view(double azimuth, double elevation, int width, int height) const;
};

} // namespace btfx::bench
