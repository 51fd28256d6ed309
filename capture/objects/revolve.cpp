#include "capture/objects/revolve.h"

#include <cassert>
#include <cmath>

namespace btfx::capture {

float profileLength(const std::vector<ProfilePoint>& keys) {
  float l = 0;
  for (size_t i = 1; i < keys.size(); ++i) l += std::hypot(keys[i].r - keys[i - 1].r, keys[i].y - keys[i - 1].y);
  return l;
}

std::vector<ProfilePoint> resampleProfile(const std::vector<ProfilePoint>& keys, float spacing) {
  std::vector<ProfilePoint> out{keys.front()};
  for (size_t i = 1; i < keys.size(); ++i) {
    const float len = std::hypot(keys[i].r - keys[i - 1].r, keys[i].y - keys[i - 1].y);
    const int n = std::max(1, int(std::ceil(len / spacing - 1e-4f)));
    for (int k = 1; k <= n; ++k) {
      const float t = float(k) / float(n);
      out.push_back({keys[i - 1].r + (keys[i].r - keys[i - 1].r) * t, keys[i - 1].y + (keys[i].y - keys[i - 1].y) * t});
    }
  }
  return out;
}

Mesh revolve(const std::vector<ProfilePoint>& profile, const std::vector<float>& azimuthsDeg,
             const std::function<float(float, float)>& displace) {
  assert(profile.size() >= 3 && profile.front().r == 0 && profile.back().r == 0);
  const uint32_t k = uint32_t(azimuthsDeg.size());
  const uint32_t rings = uint32_t(profile.size() - 2);
  Mesh m;
  m.positions.push_back({0, profile.front().y, 0});
  for (uint32_t i = 0; i < rings; ++i)
    for (uint32_t j = 0; j < k; ++j) {
      const float theta = azimuthsDeg[j] * 3.14159265358979f / 180.0f;
      const ProfilePoint p = profile[i + 1];
      const float r = p.r - (displace ? displace(azimuthsDeg[j], p.y) : 0.0f);
      m.positions.push_back({r * std::sin(theta), p.y, r * std::cos(theta)});
    }
  const uint32_t top = uint32_t(m.positions.size());
  m.positions.push_back({0, profile.back().y, 0});
  auto at = [&](uint32_t ring, uint32_t j) { return 1 + ring * k + (j % k); };
  // Increasing theta runs from +Z toward +X; seen from outside with y up that is right to left, so a
  // quad (ring i, j) - (i, j+1) - (i+1, j+1) is counter-clockwise from outside when listed below.
  for (uint32_t j = 0; j < k; ++j) m.triangles.push_back({0, at(0, j + 1), at(0, j)});
  for (uint32_t i = 0; i + 1 < rings; ++i)
    for (uint32_t j = 0; j < k; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (uint32_t j = 0; j < k; ++j) m.triangles.push_back({top, at(rings - 1, j), at(rings - 1, j + 1)});
  return m;
}

} // namespace btfx::capture
