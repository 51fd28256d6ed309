#include "capture/format/rig.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

namespace btfx::capture {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }
double deg(double rad) { return rad * 180.0 / kPi; }

int positiveMod(int x, int n) { return ((x % n) + n) % n; }

} // namespace

size_t Rig::slotCount() const {
  return size_t(turntableCount) * cameras.size() * size_t(lampCircleCount) * lamps.size();
}

bool Rig::isMissing(const Slot& s) const { return std::binary_search(missing.begin(), missing.end(), s); }

size_t slotIndex(const Rig& rig, const Slot& s) {
  return ((size_t(s.a) * rig.cameras.size() + size_t(s.b)) * size_t(rig.lampCircleCount) + size_t(s.g)) *
             rig.lamps.size() +
         size_t(s.d);
}

std::vector<Slot> Rig::allSlots() const {
  std::vector<Slot> out;
  out.reserve(slotCount());
  for (int a = 0; a < turntableCount; ++a)
    for (int b = 0; b < int(cameras.size()); ++b)
      for (int g = 0; g < lampCircleCount; ++g)
        for (int d = 0; d < int(lamps.size()); ++d) out.push_back({a, b, g, d});
  return out;
}

double azimuthDeg(const Eigen::Vector3d& d) {
  double az = deg(std::atan2(d.x(), d.z()));
  if (az < 0) az += 360.0;
  if (az >= 360.0) az -= 360.0;
  return az;
}

double elevationDeg(const Eigen::Vector3d& d) { return deg(std::asin(std::clamp(d.y(), -1.0, 1.0))); }

Eigen::Vector3d directionFromAngles(double azimuth, double elevation) {
  const double ca = std::cos(rad(azimuth)), sa = std::sin(rad(azimuth));
  const double ce = std::cos(rad(elevation)), se = std::sin(rad(elevation));
  // Snap the rounding residue of cos(90 deg) to zero so that a lamp at the zenith is written as (0, 1, 0).
  auto snap = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; };
  return {snap(ce * sa), snap(se), snap(ce * ca)};
}

Eigen::Matrix3d rotationY(double degrees) {
  return Eigen::AngleAxisd(rad(degrees), Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Vector3d cameraCentre(const RigCamera& camera) {
  const Eigen::Matrix3d R = camera.worldToCamera.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = camera.worldToCamera.topRightCorner<3, 1>();
  return -R.transpose() * t;
}

std::string slotFileName(const Slot& s, const std::string& extension) {
  char name[64];
  std::snprintf(name, sizeof name, "images/a%02d_b%02d_g%02d_d%02d.", s.a, s.b, s.g, s.d);
  return name + extension;
}

Eigen::Vector3d lightDirectionWorld(const Rig& rig, int g, int d) {
  return rotationY(g * rig.lampCircleStepDeg) * rig.lamps[size_t(d)].direction;
}

Eigen::Vector3d viewDirectionObject(const Rig& rig, const Slot& s) {
  const Eigen::Vector3d world = cameraCentre(rig.cameras[size_t(s.b)]).normalized();
  return rotationY(-s.a * rig.turntableStepDeg) * world;
}

Eigen::Vector3d lightDirectionObject(const Rig& rig, const Slot& s) {
  return rotationY(-s.a * rig.turntableStepDeg) * lightDirectionWorld(rig, s.g, s.d);
}

LatticeIndex latticeIndex(const Rig& rig, const Lattice& lattice, const Slot& s) {
  LatticeIndex i;
  i.vTheta = positiveMod(lattice.cameraAzimuthSteps[size_t(s.b)] - s.a, rig.turntableCount);
  i.vPhi = s.b;
  i.lTheta = positiveMod(lattice.lampAzimuthSteps[size_t(s.d)] + s.g - s.a, rig.lampCircleCount);
  i.lPhi = s.d;
  return i;
}

RigCamera lookAtOrigin(double distance, double azimuth, double elevation, double focalPx, int width, int height) {
  const Eigen::Vector3d centre = distance * directionFromAngles(azimuth, elevation);
  const Eigen::Vector3d z = (-centre).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  if (std::abs(z.dot(up)) > 0.999) up = -Eigen::Vector3d::UnitZ(); // looking straight down or up
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  RigCamera camera;
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  camera.worldToCamera.setIdentity();
  camera.worldToCamera.topLeftCorner<3, 3>() = R;
  camera.worldToCamera.topRightCorner<3, 1>() = -R * centre;
  // Pixel centres at integer coordinates: the image centre is at ((W-1)/2, (H-1)/2).
  camera.K << focalPx, 0, 0.5 * (width - 1), 0, focalPx, 0.5 * (height - 1), 0, 0, 1;
  return camera;
}

namespace {

// Cameras sit kCameraDistance from the axis; the focal length frames a sphere of radius ~1.2 with margin.
constexpr double kCameraDistance = 4.0;
constexpr double kFocalPerWidth = 1.55;

Rig makeRig(int width, int height, int steps, const std::vector<double>& cameraElevations,
            const std::vector<double>& lampElevations) {
  Rig rig;
  rig.width = width;
  rig.height = height;
  rig.turntableCount = steps;
  rig.turntableStepDeg = 360.0 / steps;
  rig.lampCircleCount = steps;
  rig.lampCircleStepDeg = 360.0 / steps;
  const double focal = kFocalPerWidth * std::min(width, height);
  for (size_t b = 0; b < cameraElevations.size(); ++b) {
    RigCamera camera = lookAtOrigin(kCameraDistance, 0.0, cameraElevations[b], focal, width, height);
    camera.background = "background/cam" + std::to_string(b) + ".png";
    rig.cameras.push_back(camera);
  }
  for (double e : lampElevations) rig.lamps.push_back({directionFromAngles(0.0, e)});
  rig.missing = occludedSlots(rig);
  return rig;
}

} // namespace

Rig defaultRig(int width, int height) { return makeRig(width, height, 12, {0, 30, 60}, {-60, -30, 0, 30, 60, 90}); }

Rig smallRig(int width, int height) { return makeRig(width, height, 4, {0, 30}, {-30, 30, 90}); }

std::vector<Slot> occludedSlots(const Rig& rig) {
  // The camera arc is a few degrees wide; lamps on its azimuth within its elevation span are hidden.
  constexpr double kArcHalfWidthDeg = 5.0;
  double arcAzimuth = 0, lo = 90, hi = -90;
  for (const RigCamera& c : rig.cameras) {
    const Eigen::Vector3d v = cameraCentre(c).normalized();
    arcAzimuth = azimuthDeg(v);
    lo = std::min(lo, elevationDeg(v));
    hi = std::max(hi, elevationDeg(v));
  }
  std::vector<Slot> out;
  if (rig.cameras.empty()) return out;
  for (int g = 0; g < rig.lampCircleCount; ++g)
    for (int d = 0; d < int(rig.lamps.size()); ++d) {
      const Eigen::Vector3d l = lightDirectionWorld(rig, g, d);
      const double el = elevationDeg(l);
      double dAz = std::abs(azimuthDeg(l) - arcAzimuth);
      dAz = std::min(dAz, 360.0 - dAz);
      if (dAz > kArcHalfWidthDeg || el < lo - kArcHalfWidthDeg || el > hi + kArcHalfWidthDeg) continue;
      for (int a = 0; a < rig.turntableCount; ++a)
        for (int b = 0; b < int(rig.cameras.size()); ++b) out.push_back({a, b, g, d});
    }
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace btfx::capture
