#include "acquire/carve.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include "base/parallel.h"

namespace btfx::acquire {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Points closer to a camera's plane than this (units in front of it) are not projected.
constexpr double kNear = 1e-6;
// The first pass only finds where the object is: a coarse grid over everything all cameras see.
constexpr int kLocateResolution = 32;

struct View {
  Eigen::Matrix<double, 3, 4> projection; // K [R R_y(a step) | t]: object frame to pixels
  double focal = 1;                       // fx, to turn pixel distances into object-frame units
  cv::Mat1f sd;                           // signed distance to the silhouette's outline, pixels, < 0 inside
};

// Signed distance at a sub-pixel position, bilinear. Beyond the image the distance grows where the
// border is background; where the object touches the border there is no evidence, so the value stays.
float signedDistance(const View& v, double u, double y) {
  const int w = v.sd.cols, h = v.sd.rows;
  const double cu = std::clamp(u, 0.0, double(w - 1)), cy = std::clamp(y, 0.0, double(h - 1));
  const int x0 = std::min(int(cu), std::max(w - 2, 0)), y0 = std::min(int(cy), std::max(h - 2, 0));
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const float tx = float(cu - x0), ty = float(cy - y0);
  const float top = v.sd(y0, x0) + tx * (v.sd(y0, x1) - v.sd(y0, x0));
  const float bottom = v.sd(y1, x0) + tx * (v.sd(y1, x1) - v.sd(y1, x0));
  float s = top + ty * (bottom - top);
  if (s > 0) s += float(std::hypot(u - cu, y - cy));
  return s;
}

bool project(const View& v, const Eigen::Vector3d& p, double& u, double& y, double& z) {
  const Eigen::Vector3d q = v.projection.leftCols<3>() * p + v.projection.col(3);
  z = q.z();
  if (!(z > kNear)) return false;
  u = q.x() / z;
  y = q.y() / z;
  return true;
}

enum class Class : uint8_t { Outside, Inside, Boundary };

// Conservative: every point of the cell projects within rho of the centre's projection (the image of a
// box is the convex hull of its corners' images), and the bilinear signed distance changes by at most
// sqrt(2) per pixel moved, so the margin 1.5 rho + 1 keeps a removed cell wholly outside.
Class classify(const std::vector<View>& views, const Eigen::Vector3d& centre, double half) {
  bool inside = true;
  for (const View& v : views) {
    double u, y, z;
    if (!project(v, centre, u, y, z)) {
      inside = false;
      continue;
    }
    double rho = 0;
    bool seen = true;
    for (int c = 0; c < 8 && seen; ++c) {
      const Eigen::Vector3d corner = centre + half * Eigen::Vector3d((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
      double cu, cy, cz;
      seen = project(v, corner, cu, cy, cz);
      rho = std::max(rho, std::hypot(cu - u, cy - y));
    }
    if (!seen) {
      inside = false;
      continue;
    }
    const double s = signedDistance(v, u, y), margin = 1.5 * rho + 1;
    if (s > margin) return Class::Outside;
    if (s >= -margin) inside = false;
  }
  return inside ? Class::Inside : Class::Boundary;
}

// The hull's implicit function: the largest over views of the signed distance of X's projection to the
// outline, in object-frame units at X's depth. Its zero set is the intersection of the silhouette cones.
double hullField(const std::vector<View>& views, const Eigen::Vector3d& p) {
  double f = -std::numeric_limits<double>::infinity();
  for (const View& v : views) {
    double u, y, z;
    if (!project(v, p, u, y, z)) continue;
    f = std::max(f, double(signedDistance(v, u, y)) * z / v.focal);
  }
  return std::isfinite(f) ? f : 1.0;
}

struct Octree {
  std::vector<std::array<int, 3>> boundary; // finest boundary cells
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo; // non-outside cells
  bool touchesRoot = false;
  double insideVolume = 0;
  size_t tested = 0;
};

Octree carveOctree(const std::vector<View>& views, const Eigen::Vector3d& rootLo, double rootSize, int levels, int threads) {
  Octree out;
  std::vector<std::array<int, 3>> current{{0, 0, 0}};
  for (int level = 0; level <= levels && !current.empty(); ++level) {
    const int n = 1 << level;
    const double size = rootSize / n;
    std::vector<Class> classes(current.size());
    parallelFor(current.size(), threads, [&](size_t i) {
      const auto& c = current[i];
      const Eigen::Vector3d centre = rootLo + size * Eigen::Vector3d(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
      classes[i] = classify(views, centre, 0.5 * size);
    });
    out.tested += current.size();
    std::vector<std::array<int, 3>> next;
    for (size_t i = 0; i < current.size(); ++i) {
      if (classes[i] == Class::Outside) continue;
      const auto& c = current[i];
      if (level == levels || classes[i] == Class::Inside) { // a leaf that stays
        const Eigen::Vector3d lo = rootLo + size * Eigen::Vector3d(c[0], c[1], c[2]);
        out.lo = out.lo.cwiseMin(lo);
        out.hi = out.hi.cwiseMax(lo + Eigen::Vector3d::Constant(size));
        for (int k = 0; k < 3; ++k) out.touchesRoot |= c[size_t(k)] == 0 || c[size_t(k)] == n - 1;
      }
      if (classes[i] == Class::Inside) {
        out.insideVolume += size * size * size;
      } else if (level == levels) {
        out.boundary.push_back(c);
      } else {
        for (int k = 0; k < 8; ++k) next.push_back({2 * c[0] + (k & 1), 2 * c[1] + ((k >> 1) & 1), 2 * c[2] + ((k >> 2) & 1)});
      }
    }
    current = std::move(next);
  }
  return out;
}

// The six tetrahedra of a cube's Kuhn split (corners numbered by bits x = 1, y = 2, z = 4); every cube
// split the same way, so neighbouring cubes agree on their shared faces' diagonals.
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

capture::Mesh marchingTetrahedra(const std::vector<View>& views, const std::vector<std::array<int, 3>>& cells,
                                 const Eigen::Vector3d& lo, double cell, int resolution, int threads) {
  const uint64_t n = uint64_t(resolution) + 1;
  auto key = [n](int x, int y, int z) { return (uint64_t(z) * n + uint64_t(y)) * n + uint64_t(x); };
  std::vector<uint64_t> corners;
  corners.reserve(cells.size() * 8);
  for (const auto& c : cells)
    for (int k = 0; k < 8; ++k) corners.push_back(key(c[0] + (k & 1), c[1] + ((k >> 1) & 1), c[2] + ((k >> 2) & 1)));
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  auto pointOf = [&](uint64_t k) {
    return Eigen::Vector3d(lo + cell * Eigen::Vector3d(double(k % n), double((k / n) % n), double(k / (n * n))));
  };
  std::vector<double> value(corners.size());
  parallelFor(corners.size(), threads, [&](size_t i) {
    const uint64_t k = corners[i];
    const uint64_t x = k % n, y = (k / n) % n, z = k / (n * n);
    // The root cube's faces count as outside, so that the surface is closed even if the hull reached them.
    if (x == 0 || y == 0 || z == 0 || x == n - 1 || y == n - 1 || z == n - 1) {
      value[i] = cell;
      return;
    }
    double f = hullField(views, pointOf(k));
    if (std::abs(f) < 1e-9 * cell) f = 1e-9 * cell; // no corner exactly on the surface: no degenerate crossings
    value[i] = f;
  });
  auto valueOf = [&](uint64_t k) {
    return value[size_t(std::lower_bound(corners.begin(), corners.end(), k) - corners.begin())];
  };

  capture::Mesh mesh;
  std::unordered_map<uint64_t, uint32_t> edgeVertex;
  edgeVertex.reserve(cells.size() * 4);
  auto vertexOn = [&](uint64_t a, uint64_t b, double va, double vb) {
    if (a > b) {
      std::swap(a, b);
      std::swap(va, vb);
    }
    const uint64_t edge = (a << 32) | b; // grid indices stay below 2^31 for resolution <= 1024
    auto [it, fresh] = edgeVertex.try_emplace(edge, uint32_t(mesh.positions.size()));
    if (fresh) {
      const double t = va / (va - vb);
      const Eigen::Vector3d p = pointOf(a) + t * (pointOf(b) - pointOf(a));
      mesh.positions.push_back({float(p.x()), float(p.y()), float(p.z())});
    }
    return it->second;
  };
  auto emit = [&](uint32_t i0, uint32_t i1, uint32_t i2, const Eigen::Vector3d& outward) {
    const capture::Vec3 nrm = capture::cross(mesh.positions[i1] - mesh.positions[i0], mesh.positions[i2] - mesh.positions[i0]);
    if (nrm.x * outward.x() + nrm.y * outward.y() + nrm.z * outward.z() < 0) std::swap(i1, i2);
    mesh.triangles.push_back({i0, i1, i2});
  };
  for (const auto& c : cells) {
    uint64_t id[8];
    double v[8];
    for (int k = 0; k < 8; ++k) {
      id[k] = key(c[0] + (k & 1), c[1] + ((k >> 1) & 1), c[2] + ((k >> 2) & 1));
      v[k] = valueOf(id[k]);
    }
    for (const auto& tet : kTets) {
      int in[4], out[4], ni = 0, no = 0;
      for (int k : tet) (v[k] < 0 ? in[ni++] : out[no++]) = k;
      if (ni == 0 || no == 0) continue;
      Eigen::Vector3d ci = Eigen::Vector3d::Zero(), co = Eigen::Vector3d::Zero();
      for (int i = 0; i < ni; ++i) ci += pointOf(id[in[i]]) / ni;
      for (int i = 0; i < no; ++i) co += pointOf(id[out[i]]) / no;
      const Eigen::Vector3d outward = co - ci;
      auto e = [&](int a, int b) { return vertexOn(id[a], id[b], v[a], v[b]); };
      if (ni == 1) {
        emit(e(in[0], out[0]), e(in[0], out[1]), e(in[0], out[2]), outward);
      } else if (no == 1) {
        emit(e(in[0], out[0]), e(in[1], out[0]), e(in[2], out[0]), outward);
      } else {
        const uint32_t a = e(in[0], out[0]), b = e(in[0], out[1]), cc = e(in[1], out[1]), d = e(in[1], out[0]);
        emit(a, b, cc, outward);
        emit(a, cc, d, outward);
      }
    }
  }
  return mesh;
}

std::string viewName(int a, int b) {
  char s[32];
  std::snprintf(s, sizeof s, "a%02d_b%02d", a, b);
  return s;
}

} // namespace

Result<capture::Mesh> carveVisualHull(const capture::CaptureSet& set, const Silhouettes& silhouettes,
                                      const CarveOptions& options, CarveReport* report) {
  const capture::Rig& rig = set.rig;
  const std::string where = set.dir.string();
  if (silhouettes.turntableCount != rig.turntableCount || silhouettes.cameraCount != int(rig.cameras.size()) ||
      silhouettes.masks.size() != size_t(rig.turntableCount) * rig.cameras.size())
    return inputError(where, "silhouettes", "the silhouettes are not those of this rig's views");

  auto start = Clock::now();
  CarveReport rep;
  std::vector<View> views;
  double nearest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < int(rig.cameras.size()); ++b) {
    const capture::RigCamera& cam = rig.cameras[size_t(b)];
    const double depth = cam.worldToCamera(2, 3); // the world origin (turntable axis) in camera b
    if (!(depth > 0))
      return inputError(where + "/rig.json", "cameras[" + std::to_string(b) + "].world_to_camera",
                        "the turntable axis (world origin) is not in front of the camera");
    nearest = std::min(nearest, depth);
  }
  for (int a = 0; a < rig.turntableCount; ++a)
    for (int b = 0; b < int(rig.cameras.size()); ++b) {
      const cv::Mat1b& mask = silhouettes.at(a, b);
      if (mask.empty()) continue;
      if (mask.cols != rig.width || mask.rows != rig.height)
        return inputError(where, "silhouette " + viewName(a, b), "mask size differs from the rig's image size");
      if (cv::countNonZero(mask) == 0)
        return inputError(where, "silhouette " + viewName(a, b), "the silhouette is empty: the object is not seen in this view");
      const capture::RigCamera& cam = rig.cameras[size_t(b)];
      Eigen::Matrix4d objectToWorld = Eigen::Matrix4d::Identity();
      objectToWorld.topLeftCorner<3, 3>() = capture::rotationY(a * rig.turntableStepDeg);
      const Eigen::Matrix4d objectToCamera = cam.worldToCamera * objectToWorld;
      View v;
      v.projection = cam.K * objectToCamera.topRows<3>();
      v.focal = cam.K(0, 0);
      cv::Mat1f outside, inside;
      cv::distanceTransform(mask == 0, outside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      cv::distanceTransform(mask, inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      // The outline runs half-way between pixel centres of different labels.
      v.sd = cv::Mat1f(mask.size());
      for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x) v.sd(y, x) = mask(y, x) ? 0.5f - inside(y, x) : outside(y, x) - 0.5f;
      views.push_back(std::move(v));
    }
  if (views.empty()) return inputError(where, "silhouettes", "no view has a silhouette: nothing to carve");
  rep.views = views.size();

  // Pass 1: where is the object? Start from a cube all of whose points are in front of every camera,
  // and narrow it down while a coarse carving still shrinks it (several times for far cameras, whose
  // view volume dwarfs the object).
  int locateLevels = 0;
  while ((1 << locateLevels) < kLocateResolution) ++locateLevels;
  double half = 0.8 * nearest / std::sqrt(3.0);
  Eigen::Vector3d rootLo = Eigen::Vector3d::Constant(-half);
  Eigen::Vector3d boxLo, boxHi; // the last enclosing box of the hull found
  for (int round = 0; round < 4; ++round) {
    const Octree locate = carveOctree(views, rootLo, 2 * half, locateLevels, options.threads);
    rep.cellsTested += locate.tested;
    if (locate.boundary.empty() && !(locate.insideVolume > 0))
      return inputError(where, "silhouettes", "the visual hull is empty: no volume projects inside every silhouette "
                                              "(do the silhouettes and the rig's calibration agree?)");
    if (locate.touchesRoot) {
      if (round == 0)
        return inputError(where, "silhouettes", "the silhouettes do not bound the object: the hull reaches the edge of "
                                                "the volume in front of every camera (a silhouette covering the image?)");
      break; // the previous cube was already tight: keep its box
    }
    boxLo = locate.lo;
    boxHi = locate.hi;
    const double next = 0.5 * (locate.hi - locate.lo).maxCoeff() + 2 * half / kLocateResolution;
    const Eigen::Vector3d centre = 0.5 * (locate.lo + locate.hi);
    const bool shrinking = next < 0.75 * half;
    half = next;
    rootLo = centre - Eigen::Vector3d::Constant(half);
    if (!shrinking) break;
  }

  // Pass 2 on a cube around it, two finest cells of margin on each side.
  int levels = 3;
  while ((1 << levels) < options.resolution && levels < 10) ++levels;
  const int resolution = 1 << levels;
  const Eigen::Vector3d centre = 0.5 * (boxLo + boxHi);
  const double extent = 0.5 * (boxHi - boxLo).maxCoeff() / (1.0 - 4.0 / resolution);
  const Eigen::Vector3d lo = centre - Eigen::Vector3d::Constant(extent);
  const double cell = 2 * extent / resolution;
  const Octree fine = carveOctree(views, lo, 2 * extent, levels, options.threads);
  rep.cellsTested += fine.tested;
  rep.resolution = resolution;
  rep.cellSize = cell;
  rep.boundaryCells = fine.boundary.size();
  rep.insideVolume = fine.insideVolume;
  for (int k = 0; k < 3; ++k) {
    rep.lo[k] = lo[k];
    rep.hi[k] = lo[k] + 2 * extent;
  }
  rep.carveSeconds = since(start);

  start = Clock::now();
  capture::Mesh mesh = marchingTetrahedra(views, fine.boundary, lo, cell, resolution, options.threads);
  rep.surfaceSeconds = since(start);
  if (report) *report = rep;
  if (mesh.triangles.empty())
    return inputError(where, "silhouettes", "the visual hull has no surface at resolution " + std::to_string(resolution) +
                                                " (the object is thinner than a cell, or the silhouettes disagree)");
  return mesh;
}

} // namespace btfx::acquire
