#include "capture/geometry/mesh.h"

#include <cmath>
#include <cstring>
#include <string>

namespace btfx::capture {

std::vector<Vec3> vertexNormals(const Mesh& mesh) {
  std::vector<Vec3> n(mesh.positions.size());
  for (const auto& t : mesh.triangles) {
    const Vec3 f = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (uint32_t v : t) n[v] += f; // |f| is twice the area: area weighting
  }
  for (Vec3& v : n) v = normalize(v);
  return n;
}

std::vector<Vec3> cornerNormals(const Mesh& mesh, float creaseDeg) {
  const size_t nv = mesh.positions.size(), nt = mesh.triangles.size();
  std::vector<Vec3> faceNormal(nt), faceArea(nt);
  static_assert(sizeof(Vec3) == 12);
  // Triangles around each vertex, in compressed rows.
  std::vector<uint32_t> start(nv + 1, 0), around(nt * 3);
  for (const auto& t : mesh.triangles)
    for (uint32_t v : t) ++start[v + 1];
  for (size_t i = 0; i < nv; ++i) start[i + 1] += start[i];
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (size_t f = 0; f < nt; ++f) {
    const auto& t = mesh.triangles[f];
    faceArea[f] = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    faceNormal[f] = normalize(faceArea[f]);
    for (uint32_t v : t) around[fill[v]++] = uint32_t(f);
  }
  const float cosCrease = std::cos(creaseDeg * 3.14159265f / 180.0f);
  std::vector<Vec3> out(nt * 3);
  for (size_t f = 0; f < nt; ++f)
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = mesh.triangles[f][size_t(c)];
      Vec3 sum{0, 0, 0};
      for (uint32_t i = start[v]; i < start[v + 1]; ++i)
        if (dot(faceNormal[around[i]], faceNormal[f]) >= cosCrease) sum += faceArea[around[i]];
      out[f * 3 + size_t(c)] = length(sum) > 0 ? normalize(sum) : faceNormal[f];
    }
  return out;
}

std::vector<std::byte> plyBytes(const Mesh& mesh, const std::vector<Vec3>& normals,
                                const std::vector<std::array<uint8_t, 3>>& colours) {
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment btfx\nelement vertex " +
                       std::to_string(mesh.positions.size()) + "\nproperty float x\nproperty float y\nproperty float z\n";
  if (!normals.empty()) header += "property float nx\nproperty float ny\nproperty float nz\n";
  if (!colours.empty()) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "element face " + std::to_string(mesh.triangles.size()) +
            "\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<std::byte> out;
  auto put = [&](const void* p, size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    out.insert(out.end(), b, b + n);
  };
  put(header.data(), header.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    put(&mesh.positions[i], 12); // x86-64 is little-endian, Vec3 is three packed floats
    if (!normals.empty()) put(&normals[i], 12);
    if (!colours.empty()) put(colours[i].data(), 3);
  }
  for (const auto& t : mesh.triangles) {
    const uint8_t three = 3;
    const int32_t idx[3] = {int32_t(t[0]), int32_t(t[1]), int32_t(t[2])};
    put(&three, 1);
    put(idx, 12);
  }
  return out;
}

void boundingSphere(const Mesh& mesh, Vec3& centre, float& radius) {
  Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  for (const Vec3& p : mesh.positions) {
    lo = vmin(lo, p);
    hi = vmax(hi, p);
  }
  centre = (lo + hi) * 0.5f;
  radius = 0;
  for (const Vec3& p : mesh.positions) radius = std::max(radius, length(p - centre));
}

} // namespace btfx::capture
