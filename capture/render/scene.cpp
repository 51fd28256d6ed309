#include "capture/render/scene.h"

#include "capture/objects/pattern.h"

namespace btfx::capture {

Scene::Scene(Object object, Lighting lighting)
    : object_(std::move(object)), lighting_(lighting), bvh_(object_.mesh),
      cornerNormals_(cornerNormals(object_.mesh, object_.creaseDeg)) {}

Vec3 Scene::shadingNormal(const Hit& hit) const {
  const Vec3* n = &cornerNormals_[size_t(hit.triangle) * 3];
  return normalize(n[0] * (1 - hit.b1 - hit.b2) + n[1] * hit.b1 + n[2] * hit.b2);
}

Vec3 Scene::geometricNormal(uint32_t triangle) const {
  const auto& t = object_.mesh.triangles[triangle];
  const auto& p = object_.mesh.positions;
  return normalize(cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
}

Vec3 backdropRadiance(Vec3 d) {
  // A vertical gradient and a faint weave so that the background is not a flat colour.
  const Vec3 base{0.045f, 0.065f, 0.11f};
  const float gradient = 0.85f + 0.3f * (0.5f + 0.5f * d.y);
  const float weave = 0.94f + 0.12f * valueNoise(d * 40.0f);
  return base * (gradient * weave);
}

} // namespace btfx::capture
