#include "capture/format/rig_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>

#include "base/json.h"

namespace btfx::capture {
namespace {

std::string fmt(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& message) {
  throw Failure(inputError(file, field, message));
}

nlohmann::json numbers(const double* v, int n) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}

Eigen::Matrix3d readK(const JsonField& f) {
  const std::vector<double> k = f.numbers(9);
  Eigen::Matrix3d K;
  for (int i = 0; i < 9; ++i) K(i / 3, i % 3) = k[size_t(i)];
  if (K(0, 0) <= 0 || K(1, 1) <= 0) f.fail("focal lengths fx, fy must be positive");
  if (K(0, 1) != 0 || K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1)
    f.fail("expected [fx, 0, cx, 0, fy, cy, 0, 0, 1]");
  return K;
}

Eigen::Matrix4d readRigid(const JsonField& f) {
  const std::vector<double> m = f.numbers(16);
  Eigen::Matrix4d T;
  for (int i = 0; i < 16; ++i) T(i / 4, i % 4) = m[size_t(i)];
  if (T(3, 0) != 0 || T(3, 1) != 0 || T(3, 2) != 0 || T(3, 3) != 1) f.fail("last row must be [0, 0, 0, 1]");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > kRigidTolerance || std::abs(R.determinant() - 1) > kRigidTolerance)
    f.fail("not a rigid transform (rotation part is not orthonormal with determinant +1)");
  return T;
}

Eigen::Vector3d readUnit(const JsonField& f) {
  const std::vector<double> v = f.numbers(3);
  const Eigen::Vector3d d(v[0], v[1], v[2]);
  if (std::abs(d.norm() - 1) > kUnitTolerance) f.fail("not a unit vector (length " + fmt(d.norm()) + ")");
  return d;
}

std::string readRelativePath(const JsonField& f) {
  const std::string s = f.string();
  const std::filesystem::path p(s);
  if (s.empty() || p.is_absolute()) f.fail("expected a path relative to the capture folder");
  for (const auto& part : p)
    if (part == "..") f.fail("path must stay inside the capture folder");
  return s;
}

void readCircle(const JsonField& f, int& count, double& step) {
  count = int(f["count"].integer(1, kMaxIndexCount - 1));
  step = f["step_deg"].number();
  if (std::abs(count * step - 360.0) > 1e-6)
    f.fail("count x step_deg must be 360 (a full turn), got " + fmt(count * step));
}

// Index of an angle on a lattice of step, or -1 when it is further than the tolerance from every point.
int onLattice(double angle, double origin, double step) {
  const double k = (angle - origin) / step;
  const double r = std::round(k);
  return std::abs((k - r) * step) <= kLatticeToleranceDeg ? int(r) : -1;
}

// Azimuth as whole steps, allowing for wrap-around near 360.
int azimuthSteps(double azimuth, double step, int count) {
  const int k = onLattice(azimuth, 0.0, step);
  return k < 0 ? -1 : k % count;
}

} // namespace

nlohmann::json rigToJson(const Rig& rig) {
  nlohmann::json j;
  j["format"] = kCaptureFormatName;
  j["version"] = kCaptureFormatVersion;
  j["image_size"] = {rig.width, rig.height};
  j["turntable"] = {{"count", rig.turntableCount}, {"step_deg", rig.turntableStepDeg}};
  j["cameras"] = nlohmann::json::array();
  for (const RigCamera& c : rig.cameras) {
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> K = c.K;
    const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> T = c.worldToCamera;
    j["cameras"].push_back(
        {{"K", numbers(K.data(), 9)}, {"world_to_camera", numbers(T.data(), 16)}, {"background", c.background}});
  }
  j["lamp_circle"] = {{"count", rig.lampCircleCount}, {"step_deg", rig.lampCircleStepDeg}};
  j["lamps"] = nlohmann::json::array();
  for (const RigLamp& l : rig.lamps) j["lamps"].push_back({{"direction", numbers(l.direction.data(), 3)}});
  j["missing"] = nlohmann::json::array();
  for (const Slot& s : rig.missing) j["missing"].push_back({s.a, s.b, s.g, s.d});
  return j;
}

Rig rigFromJson(const nlohmann::json& document, const std::string& file) {
  const JsonField root(document, file);
  if (root["format"].string() != kCaptureFormatName) root["format"].fail("expected \"btfx-capture\"");
  const int64_t version = root["version"].integer(0, 1 << 30);
  if (version != kCaptureFormatVersion)
    root["version"].fail("unsupported version " + std::to_string(version) + " (this btfx reads version 1)");

  Rig rig;
  const JsonField size = root["image_size"];
  if (size.size() != 2) size.fail("expected [width, height]");
  rig.width = int(size[0].integer(1, 65535));
  rig.height = int(size[1].integer(1, 65535));
  readCircle(root["turntable"], rig.turntableCount, rig.turntableStepDeg);
  readCircle(root["lamp_circle"], rig.lampCircleCount, rig.lampCircleStepDeg);

  const JsonField cameras = root["cameras"];
  if (cameras.size() < 1 || cameras.size() >= size_t(kMaxIndexCount)) cameras.fail("expected 1 to 99 cameras");
  for (size_t i = 0; i < cameras.size(); ++i) {
    RigCamera c;
    c.K = readK(cameras[i]["K"]);
    c.worldToCamera = readRigid(cameras[i]["world_to_camera"]);
    c.background = readRelativePath(cameras[i]["background"]);
    rig.cameras.push_back(c);
  }
  const JsonField lamps = root["lamps"];
  if (lamps.size() < 1 || lamps.size() >= size_t(kMaxIndexCount)) lamps.fail("expected 1 to 99 lamps");
  for (size_t i = 0; i < lamps.size(); ++i) rig.lamps.push_back({readUnit(lamps[i]["direction"])});

  const JsonField missing = root["missing"];
  for (size_t i = 0; i < missing.size(); ++i) {
    const JsonField m = missing[i];
    if (m.size() != 4) m.fail("expected [a, b, g, d]");
    Slot s;
    s.a = int(m[0].integer(0, rig.turntableCount - 1));
    s.b = int(m[1].integer(0, int64_t(rig.cameras.size()) - 1));
    s.g = int(m[2].integer(0, rig.lampCircleCount - 1));
    s.d = int(m[3].integer(0, int64_t(rig.lamps.size()) - 1));
    rig.missing.push_back(s);
  }
  std::sort(rig.missing.begin(), rig.missing.end());
  if (std::adjacent_find(rig.missing.begin(), rig.missing.end()) != rig.missing.end())
    missing.fail("a slot is listed twice");
  validateRigLattice(rig, file);
  return rig;
}

std::vector<std::string> unknownRigFields(const nlohmann::json& document) {
  std::vector<std::string> unknown;
  auto check = [&](const nlohmann::json& object, const std::string& path, std::initializer_list<const char*> known) {
    if (!object.is_object()) return;
    for (auto it = object.begin(); it != object.end(); ++it)
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return it.key() == k; }))
        unknown.push_back(path.empty() ? it.key() : path + "." + it.key());
  };
  check(document, "", {"format", "version", "image_size", "turntable", "lamp_circle", "cameras", "lamps", "missing"});
  if (!document.is_object()) return unknown;
  for (const char* circle : {"turntable", "lamp_circle"})
    if (document.contains(circle)) check(document[circle], circle, {"count", "step_deg"});
  if (document.contains("cameras") && document["cameras"].is_array())
    for (size_t i = 0; i < document["cameras"].size(); ++i)
      check(document["cameras"][i], "cameras[" + std::to_string(i) + "]", {"K", "world_to_camera", "background"});
  if (document.contains("lamps") && document["lamps"].is_array())
    for (size_t i = 0; i < document["lamps"].size(); ++i)
      check(document["lamps"][i], "lamps[" + std::to_string(i) + "]", {"direction"});
  return unknown;
}

Lattice validateRigLattice(const Rig& rig, const std::string& file) {
  Lattice lattice;
  if (rig.turntableStepDeg != rig.lampCircleStepDeg || rig.turntableCount != rig.lampCircleCount)
    fail(file, "lamp_circle", "must turn in the turntable's steps (same count and step_deg) so that light "
                              "azimuths in the object frame fall on the lattice");
  lattice.azimuthStepDeg = rig.turntableStepDeg;
  const double step = lattice.azimuthStepDeg;

  for (size_t b = 0; b < rig.cameras.size(); ++b) {
    const std::string field = "cameras[" + std::to_string(b) + "].world_to_camera";
    const Eigen::Vector3d centre = cameraCentre(rig.cameras[b]);
    if (centre.norm() < 1e-9) fail(file, field, "camera centre is at the object centre");
    const Eigen::Vector3d v = centre.normalized();
    const double el = elevationDeg(v);
    const bool pole = std::abs(el) > 90.0 - kLatticeToleranceDeg;
    const int k = pole ? 0 : azimuthSteps(azimuthDeg(v), step, rig.turntableCount);
    if (k < 0)
      fail(file, field, "camera azimuth " + fmt(azimuthDeg(v)) + " deg is not a multiple of the turntable step " +
                            fmt(step) + " deg");
    lattice.cameraAzimuthSteps.push_back(k);
    if (b == 0) lattice.viewElevation0Deg = el;
    if (b == 1) lattice.viewElevationStepDeg = el - lattice.viewElevation0Deg;
    if (b == 1 && std::abs(lattice.viewElevationStepDeg) < kLatticeToleranceDeg)
      fail(file, field, "cameras 0 and 1 are at the same elevation; elevations must be evenly spaced");
    if (b >= 2 && onLattice(el, lattice.viewElevation0Deg, lattice.viewElevationStepDeg) != int(b))
      fail(file, field, "camera elevation " + fmt(el) + " deg is off the even lattice " +
                            fmt(lattice.viewElevation0Deg) + " + b x " + fmt(lattice.viewElevationStepDeg) + " deg");
  }

  for (size_t d = 0; d < rig.lamps.size(); ++d) {
    const std::string field = "lamps[" + std::to_string(d) + "].direction";
    const Eigen::Vector3d l = rig.lamps[d].direction.normalized();
    const double el = elevationDeg(l);
    const bool pole = std::abs(el) > 90.0 - kLatticeToleranceDeg;
    const int k = pole ? 0 : azimuthSteps(azimuthDeg(l), step, rig.lampCircleCount);
    if (k < 0)
      fail(file, field, "lamp azimuth " + fmt(azimuthDeg(l)) + " deg is not a multiple of the lamp-circle step " +
                            fmt(step) + " deg");
    lattice.lampAzimuthSteps.push_back(k);
    if (d == 0) lattice.lightElevation0Deg = el;
    if (d == 1) lattice.lightElevationStepDeg = el - lattice.lightElevation0Deg;
    if (d == 1 && std::abs(lattice.lightElevationStepDeg) < kLatticeToleranceDeg)
      fail(file, field, "lamps 0 and 1 are at the same elevation; elevations must be evenly spaced");
    if (d >= 2 && onLattice(el, lattice.lightElevation0Deg, lattice.lightElevationStepDeg) != int(d))
      fail(file, field, "lamp elevation " + fmt(el) + " deg is off the even lattice " +
                            fmt(lattice.lightElevation0Deg) + " + d x " + fmt(lattice.lightElevationStepDeg) + " deg");
  }
  return lattice;
}

Result<Rig> readRigFile(const std::filesystem::path& path) {
  try {
    return rigFromJson(readJsonFile(path), path.string());
  } catch (const Failure& f) {
    return f.error();
  }
}

} // namespace btfx::capture
