#pragma once
// The paper's sample selection (section 5.1): a direction in the object frame is placed on the database
// lattice of azimuth x elevation, and the three lattice samples of the lattice triangle that holds it
// are returned with barycentric weights. The printed formula's fractions r are the remainders divided
// by the interval; azimuth wraps at 360 degrees; elevations outside the sampled range are clamped; the
// poles (where azimuth is undefined) give finite weights.
#include <array>

#include <glm/glm.hpp>

namespace btfx::engine {

// A lattice of directions: azimuth i * azimuthStep (i in [0, azimuthCount), wrapping), elevation
// elevationStart + j * elevationStep (j in [0, elevationCount)), all in degrees.
struct DirectionLattice {
  int azimuthCount = 12;
  double azimuthStep = 30;
  int elevationCount = 3;
  double elevationStart = 0;
  double elevationStep = 30;
};

struct LatticeSample {
  int azimuth = 0, elevation = 0; // lattice indices
  float weight = 0;
};

// azimuth(d) = atan2(d.x, d.z) in [0, 360), elevation(d) = asin(d.y) in [-90, 90], degrees; d is
// normalised here (a zero vector gives azimuth 0, elevation 0).
double azimuthDegrees(const glm::dvec3& d);
double elevationDegrees(const glm::dvec3& d);

// The three samples and weights (summing to 1, each in [0, 1]) for direction d.
std::array<LatticeSample, 3> latticeNeighbours(const DirectionLattice& lattice, const glm::dvec3& d);

} // namespace btfx::engine
