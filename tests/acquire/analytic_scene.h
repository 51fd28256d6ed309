#pragma once
// Analytic test objects for the geometry tests: rigs, exact silhouettes by casting one ray per pixel
// centre against a sphere or a box, and their true meshes.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "capture/geometry/polygonize.h"

#include "acquire/silhouette.h"
#include "capture/format/capture_set.h"
#include "capture/geometry/mesh.h"

namespace btfx::acquire::test {

// Whether the ray origin + t dir (t > 0, object frame) hits the object; on a hit, the first hit's
// parameter and outward unit normal.
using HitTest = std::function<bool(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double& t, Eigen::Vector3d& normal)>;

inline HitTest sphere(double radius) {
  return [radius](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t, Eigen::Vector3d& n) {
    const double a = d.squaredNorm(), b = o.dot(d), c = o.squaredNorm() - radius * radius;
    const double disc = b * b - a * c;
    if (disc < 0) return false;
    t = (-b - std::sqrt(disc)) / a;
    if (t <= 0) return false;
    n = (o + t * d).normalized();
    return true;
  };
}

inline HitTest box(double half) {
  return [half](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t, Eigen::Vector3d& n) {
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    int axis = 0;
    for (int k = 0; k < 3; ++k) {
      if (d[k] == 0) {
        if (std::abs(o[k]) > half) return false;
        continue;
      }
      double a = (-half - o[k]) / d[k], b = (half - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      if (a > t0) {
        t0 = a;
        axis = k;
      }
      t1 = std::min(t1, b);
    }
    if (t0 > t1 || t0 <= 0) return false;
    t = t0;
    n = Eigen::Vector3d::Zero();
    n[axis] = d[axis] < 0 ? 1 : -1;
    return true;
  };
}

inline HitTest sphereWithRod(double radius, double rodRadius, double rodTop) {
  const HitTest ball = sphere(radius);
  return [=](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t, Eigen::Vector3d& n) {
    bool any = ball(o, d, t, n);
    // Infinite vertical cylinder x^2 + z^2 = r^2, kept between the sphere's inside and rodTop.
    const double a = d.x() * d.x() + d.z() * d.z(), b = o.x() * d.x() + o.z() * d.z(),
                 c = o.x() * o.x() + o.z() * o.z() - rodRadius * rodRadius;
    const double disc = b * b - a * c;
    if (a > 0 && disc >= 0) {
      const double tc = (-b - std::sqrt(disc)) / a;
      const Eigen::Vector3d p = o + tc * d;
      if (tc > 0 && p.y() > 0 && p.y() < rodTop && (!any || tc < t)) {
        t = tc;
        n = Eigen::Vector3d(p.x(), 0, p.z()).normalized();
        any = true;
      }
    }
    return any;
  };
}

inline capture::Rig arcRig(int size, double distance, int steps = 12) {
  capture::Rig rig;
  rig.width = rig.height = size;
  rig.turntableCount = rig.lampCircleCount = steps;
  rig.turntableStepDeg = rig.lampCircleStepDeg = 360.0 / steps;
  const double focal = 1.55 * size * distance / 4.0;
  for (double elevation : {0.0, 30.0, 60.0}) rig.cameras.push_back(capture::lookAtOrigin(distance, 0, elevation, focal, size, size));
  rig.lamps.push_back({capture::directionFromAngles(0, 90)});
  return rig;
}

inline capture::CaptureSet inMemorySet(const capture::Rig& rig) {
  capture::CaptureSet set;
  set.dir = "analytic";
  set.rig = rig;
  return set;
}

inline void pixelRay(const capture::Rig& rig, int a, int b, double u, double v, Eigen::Vector3d& origin, Eigen::Vector3d& dir) {
  const capture::RigCamera& cam = rig.cameras[size_t(b)];
  const Eigen::Matrix3d r = cam.worldToCamera.topLeftCorner<3, 3>();
  const Eigen::Matrix3d turn = capture::rotationY(a * rig.turntableStepDeg);
  origin = turn.transpose() * capture::cameraCentre(cam);
  dir = turn.transpose() * r.transpose() * (cam.K.inverse() * Eigen::Vector3d(u, v, 1));
}

inline Silhouettes analyticSilhouettes(const capture::Rig& rig, const HitTest& hit) {
  Silhouettes s;
  s.turntableCount = rig.turntableCount;
  s.cameraCount = int(rig.cameras.size());
  for (int a = 0; a < rig.turntableCount; ++a)
    for (int b = 0; b < s.cameraCount; ++b) {
      cv::Mat1b mask(rig.height, rig.width, uint8_t(0));
      for (int y = 0; y < rig.height; ++y)
        for (int x = 0; x < rig.width; ++x) {
          Eigen::Vector3d o, d, n;
          double t;
          pixelRay(rig, a, b, x, y, o, d);
          if (hit(o, d, t, n)) mask(y, x) = 255;
        }
      s.masks.push_back(mask);
    }
  return s;
}

inline capture::Mesh cubeMesh(double half) {
  capture::Mesh m;
  for (int c = 0; c < 8; ++c)
    m.positions.push_back({float((c & 1) ? half : -half), float((c & 2) ? half : -half), float((c & 4) ? half : -half)});
  // Two CCW (outward) triangles per face.
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

inline capture::Mesh sphereMesh(double radius, float cell) {
  const float r = float(radius);
  return capture::polygonize([r](capture::Vec3 p) { return capture::length(p) - r; }, {-r - 2 * cell, -r - 2 * cell, -r - 2 * cell},
                             {r + 2 * cell, r + 2 * cell, r + 2 * cell}, cell);
}

} // namespace btfx::acquire::test
