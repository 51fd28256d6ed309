#include "acquire/reindex.h"

#include <cmath>
#include <string>

#include "base/error.h"

namespace btfx::acquire {

format::Grid databaseGrid(const capture::CaptureSet& set, size_t texelsPerEdge) {
  format::Grid g;
  g.texels = texelsPerEdge * (texelsPerEdge + 1) / 2;
  g.viewTheta = size_t(set.rig.turntableCount);
  g.viewPhi = set.rig.cameras.size();
  g.lightTheta = size_t(set.rig.turntableCount);
  g.lightPhi = set.rig.lamps.size();
  return g;
}

void samplingSteps(const capture::CaptureSet& set, float out[4]) {
  const capture::Lattice& l = set.lattice;
  const std::string rig = (set.dir / "rig.json").string();
  // The database's sampling intervals are positive (format/FORMATS.md): phi index i is start + i x step.
  if (l.viewElevationStepDeg < 0)
    throw Failure(inputError(rig, "cameras", "camera elevations decrease with the camera index; the raw database "
                                             "needs them increasing (reorder the cameras)"));
  if (l.lightElevationStepDeg < 0)
    throw Failure(inputError(rig, "lamps", "lamp elevations decrease with the lamp index; the raw database needs "
                                           "them increasing (reorder the lamps)"));
  const float az = float(l.azimuthStepDeg);
  out[0] = az;
  out[1] = l.viewElevationStepDeg != 0 ? float(l.viewElevationStepDeg) : az;
  out[2] = az;
  out[3] = l.lightElevationStepDeg != 0 ? float(l.lightElevationStepDeg) : az;
}

size_t textureIndex(const format::Grid& g, const capture::LatticeIndex& i) {
  return ((size_t(i.vTheta) * g.viewPhi + size_t(i.vPhi)) * g.lightTheta + size_t(i.lTheta)) * g.lightPhi +
         size_t(i.lPhi);
}

size_t slotTexture(const capture::CaptureSet& set, const format::Grid& grid, const capture::Slot& s) {
  return textureIndex(grid, capture::latticeIndex(set.rig, set.lattice, s));
}

Eigen::Vector3d latticeViewDirection(const capture::Lattice& l, const capture::LatticeIndex& i) {
  return capture::directionFromAngles(i.vTheta * l.azimuthStepDeg,
                                      l.viewElevation0Deg + i.vPhi * l.viewElevationStepDeg);
}

Eigen::Vector3d latticeLightDirection(const capture::Lattice& l, const capture::LatticeIndex& i) {
  return capture::directionFromAngles(i.lTheta * l.azimuthStepDeg,
                                      l.lightElevation0Deg + i.lPhi * l.lightElevationStepDeg);
}

} // namespace btfx::acquire
