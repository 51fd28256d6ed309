#include "capture/render/bvh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace btfx::capture {
namespace {

constexpr int kBins = 16;         // SAH bins: 16 is within a few per cent of a full sweep
constexpr uint32_t kLeafSize = 4; // triangles per leaf at most, unless they cannot be split

float area(Vec3 lo, Vec3 hi) {
  const Vec3 d = hi - lo;
  return d.x * d.y + d.y * d.z + d.z * d.x;
}

struct RayPrecomputed {
  int kx, ky, kz;
  float sx, sy, sz;
  Vec3 inv;
};

RayPrecomputed precompute(const Ray& ray) {
  RayPrecomputed p;
  const float d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  const float ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
  p.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
  p.kx = (p.kz + 1) % 3;
  p.ky = (p.kx + 1) % 3;
  if (d[p.kz] < 0) std::swap(p.kx, p.ky);
  p.sx = d[p.kx] / d[p.kz];
  p.sy = d[p.ky] / d[p.kz];
  p.sz = 1.0f / d[p.kz];
  // A zero component gives an infinite inverse, which the slab test handles.
  p.inv = {1.0f / d[0], 1.0f / d[1], 1.0f / d[2]};
  return p;
}

inline __attribute__((always_inline)) bool slab(const Vec3& lo, const Vec3& hi, const Vec3& o, const Vec3& inv,
                                                float tMin, float tMax, float& tNear) {
  // NaN (0 * inf on a slab face) must not shrink the interval: the comparisons below keep t0, t1 then.
  float ax = (lo.x - o.x) * inv.x, bx = (hi.x - o.x) * inv.x;
  float ay = (lo.y - o.y) * inv.y, by = (hi.y - o.y) * inv.y;
  float az = (lo.z - o.z) * inv.z, bz = (hi.z - o.z) * inv.z;
  if (ax > bx) std::swap(ax, bx);
  if (ay > by) std::swap(ay, by);
  if (az > bz) std::swap(az, bz);
  float t0 = ax > tMin ? ax : tMin, t1 = bx < tMax ? bx : tMax;
  t0 = ay > t0 ? ay : t0;
  t1 = by < t1 ? by : t1;
  t0 = az > t0 ? az : t0;
  t1 = bz < t1 ? bz : t1;
  tNear = t0;
  return t0 <= t1;
}

} // namespace

Bvh::Bvh(const Mesh& mesh) {
  const uint32_t n = uint32_t(mesh.triangles.size());
  std::vector<Vec3> centroids(n), lo(n), hi(n);
  for (uint32_t i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[i];
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    lo[i] = vmin(a, vmin(b, c));
    hi[i] = vmax(a, vmax(b, c));
    centroids[i] = (lo[i] + hi[i]) * 0.5f;
  }
  original_.resize(n);
  std::iota(original_.begin(), original_.end(), 0u);
  nodes_.reserve(2 * size_t(n) + 1);
  nodes_.emplace_back();
  if (n > 0) build(0, 0, n, centroids, lo, hi);
  triangles_.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[original_[i]];
    triangles_[i] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
  }
}

void Bvh::build(uint32_t node, uint32_t first, uint32_t count, std::vector<Vec3>& centroids, std::vector<Vec3>& lo,
                std::vector<Vec3>& hi) {
  Vec3 blo{1e30f, 1e30f, 1e30f}, bhi{-1e30f, -1e30f, -1e30f}, clo = blo, chi = bhi;
  for (uint32_t i = first; i < first + count; ++i) {
    const uint32_t t = original_[i];
    blo = vmin(blo, lo[t]);
    bhi = vmax(bhi, hi[t]);
    clo = vmin(clo, centroids[t]);
    chi = vmax(chi, centroids[t]);
  }
  nodes_[node].lo = blo;
  nodes_[node].hi = bhi;
  nodes_[node].first = first;
  nodes_[node].count = count;
  if (count <= kLeafSize) return;

  // Binned SAH over the axis of greatest centroid extent.
  const Vec3 ext = chi - clo;
  const int axis = ext.x > ext.y ? (ext.x > ext.z ? 0 : 2) : (ext.y > ext.z ? 1 : 2);
  if (ext[axis] <= 0) return; // all centroids coincide: a leaf
  struct Bin {
    Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    uint32_t count = 0;
  } bins[kBins];
  const float scale = float(kBins) / ext[axis];
  auto binOf = [&](uint32_t t) { return std::min(kBins - 1, int((centroids[t][axis] - clo[axis]) * scale)); };
  for (uint32_t i = first; i < first + count; ++i) {
    const uint32_t t = original_[i];
    Bin& b = bins[binOf(t)];
    b.lo = vmin(b.lo, lo[t]);
    b.hi = vmax(b.hi, hi[t]);
    ++b.count;
  }
  float rightCost[kBins];
  {
    Vec3 l{1e30f, 1e30f, 1e30f}, h{-1e30f, -1e30f, -1e30f};
    uint32_t c = 0;
    for (int i = kBins - 1; i > 0; --i) {
      l = vmin(l, bins[i].lo);
      h = vmax(h, bins[i].hi);
      c += bins[i].count;
      rightCost[i] = c ? area(l, h) * float(c) : 0;
    }
  }
  float best = 1e30f;
  int split = -1;
  Vec3 l{1e30f, 1e30f, 1e30f}, h{-1e30f, -1e30f, -1e30f};
  uint32_t c = 0;
  for (int i = 0; i + 1 < kBins; ++i) {
    l = vmin(l, bins[i].lo);
    h = vmax(h, bins[i].hi);
    c += bins[i].count;
    if (c == 0 || c == count) continue;
    const float cost = area(l, h) * float(c) + rightCost[i + 1];
    if (cost < best) {
      best = cost;
      split = i;
    }
  }
  if (split < 0 || best >= area(blo, bhi) * float(count)) return; // splitting does not pay
  const auto mid = std::partition(original_.begin() + first, original_.begin() + first + count,
                                  [&](uint32_t t) { return binOf(t) <= split; });
  const uint32_t leftCount = uint32_t(mid - (original_.begin() + first));
  const uint32_t left = uint32_t(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build(left, first, leftCount, centroids, lo, hi);
  build(left + 1, first + leftCount, count - leftCount, centroids, lo, hi);
}

template <bool kAnyHit>
bool Bvh::traverse(const Ray& ray, float tMin, float tMax, Hit* hit) const {
  if (triangles_.empty()) return false;
  const RayPrecomputed p = precompute(ray);
  uint32_t stack[128]; // SAH trees over up to kMaxTriangles stay far shallower than 64 levels
  int top = 0;
  stack[top++] = 0;
  bool found = false;
  float best = tMax;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    float tNear;
    if (!slab(node.lo, node.hi, ray.origin, p.inv, tMin, best, tNear)) continue;
    if (node.count == 0) {
      const Node& a = nodes_[node.first];
      const Node& b = nodes_[node.first + 1];
      float ta, tb;
      const bool ha = slab(a.lo, a.hi, ray.origin, p.inv, tMin, best, ta);
      const bool hb = slab(b.lo, b.hi, ray.origin, p.inv, tMin, best, tb);
      // Push the farther child first so that the nearer is visited first.
      if (ha && hb) {
        if (ta <= tb) {
          stack[top++] = node.first + 1;
          stack[top++] = node.first;
        } else {
          stack[top++] = node.first;
          stack[top++] = node.first + 1;
        }
      } else if (ha) {
        stack[top++] = node.first;
      } else if (hb) {
        stack[top++] = node.first + 1;
      }
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const Triangle& tri = triangles_[i];
      const Vec3 A3 = tri.a - ray.origin, B3 = tri.b - ray.origin, C3 = tri.c - ray.origin;
      const float A[3] = {A3.x, A3.y, A3.z}, B[3] = {B3.x, B3.y, B3.z}, C[3] = {C3.x, C3.y, C3.z};
      const float ax = A[p.kx] - p.sx * A[p.kz], ay = A[p.ky] - p.sy * A[p.kz];
      const float bx = B[p.kx] - p.sx * B[p.kz], by = B[p.ky] - p.sy * B[p.kz];
      const float cx = C[p.kx] - p.sx * C[p.kz], cy = C[p.ky] - p.sy * C[p.kz];
      float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
      if (u == 0 || v == 0 || w == 0) { // on an edge: decide in double so that exactly one side wins
        u = float(double(cx) * double(by) - double(cy) * double(bx));
        v = float(double(ax) * double(cy) - double(ay) * double(cx));
        w = float(double(bx) * double(ay) - double(by) * double(ax));
      }
      if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) continue;
      const float det = u + v + w;
      if (det == 0) continue;
      const float T = u * p.sz * A[p.kz] + v * p.sz * B[p.kz] + w * p.sz * C[p.kz];
      const float t = T / det;
      if (!(t > tMin && t < best)) continue;
      if constexpr (kAnyHit) return true;
      best = t;
      found = true;
      hit->t = t;
      hit->triangle = original_[i];
      hit->b1 = v / det;
      hit->b2 = w / det;
    }
  }
  return found;
}

bool Bvh::closest(const Ray& ray, float tMin, float tMax, Hit& hit) const {
  return traverse<false>(ray, tMin, tMax, &hit);
}

bool Bvh::occluded(const Ray& ray, float tMin, float tMax) const {
  return traverse<true>(ray, tMin, tMax, nullptr);
}

} // namespace btfx::capture
