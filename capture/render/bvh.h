#pragma once
// A bounding-volume hierarchy over a triangle mesh for the platform's CPU ray tracer: binned-SAH build,
// watertight ray-triangle tests (Woop, Benthin, Wald 2013) so that rays never slip between the
// triangles of a closed mesh, closest-hit and any-hit (shadow) queries. Immutable after the build, so
// any number of threads may trace at once.
#include <cstdint>
#include <vector>

#include "capture/geometry/mesh.h"

namespace btfx::capture {

struct Ray {
  Vec3 origin;
  Vec3 direction; // need not be unit; t is in units of direction
};

struct Hit {
  float t = 0;
  uint32_t triangle = 0; // index into the mesh's triangles
  float b1 = 0, b2 = 0;  // barycentric weights of the triangle's corners 1 and 2
};

class Bvh {
public:
  // Builds over mesh (which the Bvh copies what it needs from; the mesh may go away).
  explicit Bvh(const Mesh& mesh);

  // The closest hit with t in (tMin, tMax), or false.
  bool closest(const Ray& ray, float tMin, float tMax, Hit& hit) const;
  // Whether anything is hit with t in (tMin, tMax).
  bool occluded(const Ray& ray, float tMin, float tMax) const;

  size_t nodeCount() const { return nodes_.size(); }

private:
  struct Node {
    Vec3 lo;
    uint32_t first = 0; // leaf: first triangle; inner: left child (right = left + 1)
    Vec3 hi;
    uint32_t count = 0; // triangles in a leaf, 0 for an inner node
  };
  struct Triangle {
    Vec3 a, b, c;
  };
  template <bool kAnyHit>
  bool traverse(const Ray& ray, float tMin, float tMax, Hit* hit) const;
  void build(uint32_t node, uint32_t first, uint32_t count, std::vector<Vec3>& centroids,
             std::vector<Vec3>& lo, std::vector<Vec3>& hi);

  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_; // in leaf order
  std::vector<uint32_t> original_;  // leaf order to mesh triangle index
};

} // namespace btfx::capture
