#include "capture/geometry/polygonize.h"

#include <cmath>
#include <unordered_map>

namespace btfx::capture {
namespace {

// The six tetrahedra of a cube's Kuhn split: corner 0 to corner 7 along each axis order.
// Corners are numbered by bits (x = 1, y = 2, z = 4).
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

} // namespace

Mesh polygonize(const std::function<float(Vec3)>& sdf, Vec3 lo, Vec3 hi, float cell) {
  const int nx = int(std::ceil((hi.x - lo.x) / cell)) + 1, ny = int(std::ceil((hi.y - lo.y) / cell)) + 1,
            nz = int(std::ceil((hi.z - lo.z) / cell)) + 1;
  auto point = [&](int x, int y, int z) { return lo + Vec3{float(x), float(y), float(z)} * cell; };
  auto index = [&](int x, int y, int z) { return uint32_t((size_t(z) * size_t(ny) + size_t(y)) * size_t(nx) + size_t(x)); };
  std::vector<float> value(size_t(nx) * size_t(ny) * size_t(nz));
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        float v = sdf(point(x, y, z));
        if (std::abs(v) < 1e-7f) v = 1e-7f; // no grid point exactly on the surface: no degenerate crossings
        value[index(x, y, z)] = v;
      }

  Mesh mesh;
  std::unordered_map<uint64_t, uint32_t> edgeVertex;
  auto vertexOn = [&](uint32_t a, uint32_t b, Vec3 pa, Vec3 pb) {
    if (a > b) {
      std::swap(a, b);
      std::swap(pa, pb);
    }
    const uint64_t key = (uint64_t(a) << 32) | b;
    auto [it, fresh] = edgeVertex.try_emplace(key, uint32_t(mesh.positions.size()));
    if (fresh) {
      const float t = value[a] / (value[a] - value[b]);
      mesh.positions.push_back(lerp(pa, pb, t));
    }
    return it->second;
  };
  auto emit = [&](uint32_t i0, uint32_t i1, uint32_t i2, Vec3 outward) {
    const Vec3 n = cross(mesh.positions[i1] - mesh.positions[i0], mesh.positions[i2] - mesh.positions[i0]);
    if (dot(n, outward) < 0) std::swap(i1, i2);
    mesh.triangles.push_back({i0, i1, i2});
  };

  for (int z = 0; z + 1 < nz; ++z)
    for (int y = 0; y + 1 < ny; ++y)
      for (int x = 0; x + 1 < nx; ++x) {
        uint32_t id[8];
        Vec3 p[8];
        bool any = false, all = true;
        for (int c = 0; c < 8; ++c) {
          const int cx = x + (c & 1), cy = y + ((c >> 1) & 1), cz = z + ((c >> 2) & 1);
          id[c] = index(cx, cy, cz);
          p[c] = point(cx, cy, cz);
          any |= value[id[c]] < 0;
          all &= value[id[c]] < 0;
        }
        if (!any || all) continue;
        for (const auto& tet : kTets) {
          int in[4], out[4], ni = 0, no = 0;
          for (int c : tet) (value[id[c]] < 0 ? in[ni++] : out[no++]) = c;
          if (ni == 0 || no == 0) continue;
          Vec3 ci{0, 0, 0}, co{0, 0, 0};
          for (int i = 0; i < ni; ++i) ci += p[in[i]] * (1.0f / float(ni));
          for (int i = 0; i < no; ++i) co += p[out[i]] * (1.0f / float(no));
          const Vec3 outward = co - ci;
          auto v = [&](int a, int b) { return vertexOn(id[a], id[b], p[a], p[b]); };
          if (ni == 1) {
            emit(v(in[0], out[0]), v(in[0], out[1]), v(in[0], out[2]), outward);
          } else if (no == 1) {
            emit(v(in[0], out[0]), v(in[1], out[0]), v(in[2], out[0]), outward);
          } else {
            const uint32_t a = v(in[0], out[0]), b = v(in[0], out[1]), c = v(in[1], out[1]), d = v(in[1], out[0]);
            emit(a, b, c, outward);
            emit(a, c, d, outward);
          }
        }
      }

  // Newton steps onto the zero set along the numerical gradient.
  const float h = cell * 0.05f;
  for (Vec3& q : mesh.positions)
    for (int step = 0; step < 2; ++step) {
      const float f = sdf(q);
      const Vec3 g{(sdf(q + Vec3{h, 0, 0}) - sdf(q - Vec3{h, 0, 0})) / (2 * h),
                   (sdf(q + Vec3{0, h, 0}) - sdf(q - Vec3{0, h, 0})) / (2 * h),
                   (sdf(q + Vec3{0, 0, h}) - sdf(q - Vec3{0, 0, h})) / (2 * h)};
      const float g2 = dot(g, g);
      if (g2 < 1e-12f) break;
      Vec3 move = g * (f / g2);
      // Never further than half a cell: the grid vertex is already within a cell of the surface.
      const float len = length(move);
      if (len > 0.5f * cell) move = move * (0.5f * cell / len);
      q = q - move;
    }
  return mesh;
}

} // namespace btfx::capture
