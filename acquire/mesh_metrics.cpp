#include "acquire/mesh_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include "acquire/closest_point.h"
#include "base/parallel.h"

namespace btfx::acquire {
namespace {

Eigen::Vector3d toEigen(capture::Vec3 v) { return {v.x, v.y, v.z}; }

// splitmix64: a seeded stream that is the same on every platform (std distributions are not).
struct Random {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
};

// Mean and maximum of the distances from points to mesh's surface.
void distancesTo(const std::vector<Eigen::Vector3d>& points, const ClosestPoint& mesh, double& mean, double& max) {
  std::vector<double> d(points.size());
  parallelFor(points.size(), 0, [&](size_t i) { d[i] = mesh.nearest(points[i]).distance; });
  mean = points.empty() ? 0 : std::accumulate(d.begin(), d.end(), 0.0) / double(d.size());
  max = d.empty() ? 0 : *std::max_element(d.begin(), d.end());
}

} // namespace

std::vector<Eigen::Vector3d> sampleSurface(const capture::Mesh& mesh, int count, uint64_t seed) {
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = toEigen(mesh.positions[t[0]]), b = toEigen(mesh.positions[t[1]]),
                          c = toEigen(mesh.positions[t[2]]);
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  std::vector<Eigen::Vector3d> points;
  if (!(total > 0) || count <= 0) return points;
  Random random{seed};
  points.reserve(size_t(count));
  for (int i = 0; i < count; ++i) {
    const double pick = random.uniform() * total;
    const size_t k = size_t(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    const auto& t = mesh.triangles[std::min(k, mesh.triangles.size() - 1)];
    // Uniform on the triangle: the square-root warp of two uniforms.
    const double r1 = std::sqrt(random.uniform()), r2 = random.uniform();
    points.push_back((1 - r1) * toEigen(mesh.positions[t[0]]) + r1 * (1 - r2) * toEigen(mesh.positions[t[1]]) +
                     r1 * r2 * toEigen(mesh.positions[t[2]]));
  }
  return points;
}

MeshDistance chamferDistance(const capture::Mesh& a, const capture::Mesh& b, int samples, uint64_t seed) {
  MeshDistance out;
  capture::Vec3 centre;
  float radius = 0;
  if (!b.positions.empty()) capture::boundingSphere(b, centre, radius);
  out.radius = radius;
  const std::vector<Eigen::Vector3d> pa = sampleSurface(a, samples, seed), pb = sampleSurface(b, samples, seed + 1);
  if (pa.empty() || pb.empty()) return out;
  const ClosestPoint ca(a), cb(b);
  double maxA = 0, maxB = 0;
  distancesTo(pa, cb, out.aToB, maxA);
  distancesTo(pb, ca, out.bToA, maxB);
  out.chamfer = 0.5 * (out.aToB + out.bToA);
  out.hausdorff = std::max(maxA, maxB);
  return out;
}

MeshTopology checkTopology(const capture::Mesh& mesh) {
  MeshTopology out;
  // Directed edge (from, to) -> how many triangles run it that way.
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  std::vector<std::vector<uint32_t>> around(mesh.positions.size()); // triangles at each vertex
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++out.degenerateTriangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      ++directed[{t[size_t(k)], t[size_t((k + 1) % 3)]}];
      around[t[size_t(k)]].push_back(f);
    }
    const Eigen::Vector3d a = toEigen(mesh.positions[t[0]]), b = toEigen(mesh.positions[t[1]]),
                          c = toEigen(mesh.positions[t[2]]);
    out.signedVolume += a.dot(b.cross(c)) / 6;
  }
  for (const auto& [edge, n] : directed) {
    if (edge.first > edge.second && directed.count({edge.second, edge.first})) continue; // counted from the other side
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    const int total = n + back;
    if (total == 1) ++out.boundaryEdges;
    else if (total > 2) ++out.nonManifoldEdges;
    else if (n != 1 || back != 1) ++out.inconsistentEdges;
  }
  // A vertex is manifold when its triangles are connected through shared edges into one fan.
  for (uint32_t v = 0; v < around.size(); ++v) {
    const auto& faces = around[v];
    if (faces.empty()) continue;
    std::vector<int> group(faces.size());
    std::iota(group.begin(), group.end(), 0);
    auto root = [&](int i) {
      while (group[size_t(i)] != i) i = group[size_t(i)] = group[size_t(group[size_t(i)])];
      return i;
    };
    auto others = [&](uint32_t f) {
      const auto& t = mesh.triangles[f];
      std::array<uint32_t, 2> o{};
      int k = 0;
      for (uint32_t x : t)
        if (x != v && k < 2) o[size_t(k++)] = x;
      return o;
    };
    for (size_t i = 0; i < faces.size(); ++i)
      for (size_t j = i + 1; j < faces.size(); ++j) {
        const auto oi = others(faces[i]), oj = others(faces[j]);
        const bool share = oi[0] == oj[0] || oi[0] == oj[1] || oi[1] == oj[0] || oi[1] == oj[1];
        if (share) group[size_t(root(int(i)))] = root(int(j));
      }
    int roots = 0;
    for (size_t i = 0; i < faces.size(); ++i) roots += root(int(i)) == int(i);
    if (roots > 1) ++out.nonManifoldVertices;
  }
  return out;
}

capture::Mesh transformed(const capture::Mesh& mesh, const Eigen::Matrix4d& transform) {
  capture::Mesh out = mesh;
  for (capture::Vec3& p : out.positions) {
    const Eigen::Vector3d q = transform.topLeftCorner<3, 3>() * toEigen(p) + transform.topRightCorner<3, 1>();
    p = {float(q.x()), float(q.y()), float(q.z())};
  }
  return out;
}

} // namespace btfx::acquire
