#pragma once
// Measuring meshes: points sampled uniformly by area, the symmetric Chamfer distance between two
// surfaces (to the nearest point on the other's triangles, not its vertices), and the topology checks an
// acquired mesh must pass (closed, 2-manifold, consistently oriented outward).
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "capture/geometry/mesh.h"

namespace btfx::acquire {

// count points on mesh's surface, uniform by area, reproducible from seed (independent of threads).
// A mesh of zero area gives no points.
std::vector<Eigen::Vector3d> sampleSurface(const capture::Mesh& mesh, int count, uint64_t seed);

struct MeshDistance {
  double aToB = 0;      // mean distance from a's surface to b's
  double bToA = 0;      // mean distance from b's surface to a's
  double chamfer = 0;   // (aToB + bToA) / 2
  double hausdorff = 0; // largest sampled distance either way
  double radius = 0;    // bounding radius of b (the reference), capture::boundingSphere
  double percent() const { return radius > 0 ? 100 * chamfer / radius : 0; } // chamfer as % of radius
};

// Symmetric Chamfer distance of surfaces a and b (b is the reference, e.g. the true mesh): `samples`
// area-uniform points on each, each to the nearest point of the other's triangles. Both meshes must
// have triangles of non-zero total area; otherwise every field is 0 except radius.
MeshDistance chamferDistance(const capture::Mesh& a, const capture::Mesh& b, int samples = 20000, uint64_t seed = 1);

struct MeshTopology {
  size_t boundaryEdges = 0;     // edges with one triangle: 0 when closed
  size_t nonManifoldEdges = 0;  // edges with more than two triangles
  size_t inconsistentEdges = 0; // edges whose two triangles run it in the same direction (orientation flips)
  size_t nonManifoldVertices = 0; // vertices whose triangles form more than one fan
  size_t degenerateTriangles = 0; // triangles with a repeated vertex
  double signedVolume = 0;      // positive for a closed mesh oriented outward
  bool closed() const { return boundaryEdges == 0; }
  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0 && degenerateTriangles == 0; }
  bool orientedOutward() const { return inconsistentEdges == 0 && signedVolume > 0; }
  bool ok() const { return closed() && manifold() && orientedOutward(); }
};

MeshTopology checkTopology(const capture::Mesh& mesh);

// A rigid transform (row-major [R t; 0 1] as Eigen) applied to every vertex.
capture::Mesh transformed(const capture::Mesh& mesh, const Eigen::Matrix4d& transform);

} // namespace btfx::acquire
