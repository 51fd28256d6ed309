#include "acquire/closest_point.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace btfx::acquire {
namespace {

constexpr uint32_t kLeafSize = 4; // few triangles per leaf: the point-triangle test is dearer than a box test

Eigen::Vector3d toEigen(capture::Vec3 v) { return {v.x, v.y, v.z}; }

double boxDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

} // namespace

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return a; // degenerate (zero-area) triangle
  const double v = vb / denom, w = vc / denom;
  return a + ab * v + ac * w;
}

ClosestPoint::ClosestPoint(const capture::Mesh& mesh) {
  assert(!mesh.triangles.empty());
  triangles_.reserve(mesh.triangles.size());
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    triangles_.push_back({toEigen(mesh.positions[t[0]]), toEigen(mesh.positions[t[1]]), toEigen(mesh.positions[t[2]]),
                          uint32_t(i)});
  }
  nodes_.reserve(2 * triangles_.size() / kLeafSize + 1);
  build(0, uint32_t(triangles_.size()));
}

void ClosestPoint::build(uint32_t first, uint32_t count) {
  const uint32_t index = uint32_t(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Eigen::Vector3d clo = lo, chi = hi;
  for (uint32_t i = first; i < first + count; ++i) {
    const Triangle& t = triangles_[i];
    lo = lo.cwiseMin(t.a).cwiseMin(t.b).cwiseMin(t.c);
    hi = hi.cwiseMax(t.a).cwiseMax(t.b).cwiseMax(t.c);
    const Eigen::Vector3d centroid = (t.a + t.b + t.c) / 3;
    clo = clo.cwiseMin(centroid);
    chi = chi.cwiseMax(centroid);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const uint32_t half = count / 2;
  std::nth_element(triangles_.begin() + first, triangles_.begin() + first + half, triangles_.begin() + first + count,
                   [axis](const Triangle& x, const Triangle& y) {
                     const double cx = x.a[axis] + x.b[axis] + x.c[axis], cy = y.a[axis] + y.b[axis] + y.c[axis];
                     return cx < cy || (cx == cy && x.original < y.original);
                   });
  build(first, half);
  nodes_[index].right = uint32_t(nodes_.size());
  build(first + half, count - half);
}

SurfacePoint ClosestPoint::nearest(const Eigen::Vector3d& query) const {
  SurfacePoint best;
  double best2 = std::numeric_limits<double>::infinity();
  uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (boxDistance2(query, node.lo, node.hi) >= best2) continue;
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        const Triangle& t = triangles_[i];
        const Eigen::Vector3d q = closestPointOnTriangle(query, t.a, t.b, t.c);
        const double d2 = (q - query).squaredNorm();
        if (d2 < best2 || (d2 == best2 && t.original < best.triangle)) {
          best2 = d2;
          best.point = q;
          best.triangle = t.original;
          const Eigen::Vector3d n = (t.b - t.a).cross(t.c - t.a);
          const double len = n.norm();
          best.normal = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
        }
      }
      continue;
    }
    // Nearer child last, so it is searched first.
    const uint32_t left = uint32_t(&node - nodes_.data()) + 1, right = node.right;
    const double dl = boxDistance2(query, nodes_[left].lo, nodes_[left].hi);
    const double dr = boxDistance2(query, nodes_[right].lo, nodes_[right].hi);
    if (dl < dr) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  best.distance = std::sqrt(best2);
  return best;
}

} // namespace btfx::acquire
