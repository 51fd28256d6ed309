#pragma once
// Nearest point on a triangle mesh's surface (not just its vertices) for ICP and mesh distances: a
// bounding-volume hierarchy over the triangles, searched nearest box first with pruning. Immutable after
// the build, so any number of threads may query at once.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "capture/geometry/mesh.h"

namespace btfx::acquire {

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero(); // the nearest point on the surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // unit normal of its triangle (CCW outward)
  double distance = 0;
  uint32_t triangle = 0;
};

class ClosestPoint {
public:
  // Builds over mesh (copied; the mesh may go away). The mesh must have at least one triangle (assert).
  explicit ClosestPoint(const capture::Mesh& mesh);
  SurfacePoint nearest(const Eigen::Vector3d& query) const;

private:
  struct Node {
    Eigen::Vector3d lo, hi;
    uint32_t first = 0, count = 0; // leaf: triangles [first, first + count); inner: count 0
    uint32_t right = 0;            // inner: the right child; the left one follows the node (depth-first)
  };
  struct Triangle {
    Eigen::Vector3d a, b, c;
    uint32_t original = 0;
  };
  void build(uint32_t first, uint32_t count);
  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;
};

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

} // namespace btfx::acquire
