// A stuffed bear: head, snout, ears, arms and legs blended into a body (an implicit surface, polygonised
// and decimated to the requested triangle count). The blends between limbs and body are the concavities
// a visual hull cannot see. Soft, low-gloss fur with a fuzzy sheen and fibre-scale bump.
#include <algorithm>
#include <cmath>

#include "capture/geometry/polygonize.h"
#include "capture/objects/object.h"
#include "capture/objects/pattern.h"

namespace btfx::capture {
namespace {

float sphere(Vec3 p, Vec3 c, float r) { return length(p - c) - r; }

// An ellipsoid's distance, scaled to be about right near the surface.
float ellipsoid(Vec3 p, Vec3 c, Vec3 r) {
  const Vec3 q = (p - c) * Vec3{1 / r.x, 1 / r.y, 1 / r.z};
  const float k = length(q);
  return (k - 1) * std::min({r.x, r.y, r.z});
}

float capsule(Vec3 p, Vec3 a, Vec3 b, float r) {
  const Vec3 ab = b - a;
  const float t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0f, 1.0f);
  return length(p - (a + ab * t)) - r;
}

// Polynomial smooth minimum; k is the blend width.
float smoothMin(float a, float b, float k) {
  const float h = std::clamp(0.5f + 0.5f * (b - a) / k, 0.0f, 1.0f);
  return b + (a - b) * h - k * h * (1 - h);
}

struct Parts {
  float body, head, snout, ears, arms, legs, eyes, nose;
};

Parts parts(Vec3 p) {
  Vec3 m{std::abs(p.x), p.y, p.z}; // left-right symmetric
  Parts s;
  s.body = ellipsoid(p, {0, -0.28f, 0}, {0.40f, 0.46f, 0.34f});
  s.head = sphere(p, {0, 0.40f, 0.02f}, 0.30f);
  s.snout = ellipsoid(p, {0, 0.33f, 0.27f}, {0.13f, 0.10f, 0.10f});
  s.ears = ellipsoid(m, {0.22f, 0.66f, 0}, {0.11f, 0.11f, 0.055f});
  s.arms = capsule(m, {0.30f, -0.05f, 0.04f}, {0.52f, -0.30f, 0.20f}, 0.10f);
  s.legs = capsule(m, {0.20f, -0.62f, 0.06f}, {0.26f, -0.70f, 0.36f}, 0.13f);
  s.eyes = sphere(m, {0.11f, 0.47f, 0.255f}, 0.04f);
  s.nose = sphere(p, {0, 0.37f, 0.37f}, 0.04f);
  return s;
}

float bearSdf(Vec3 p) {
  const Parts s = parts(p);
  float d = smoothMin(s.body, s.head, 0.08f);
  d = smoothMin(d, s.snout, 0.04f);
  d = smoothMin(d, s.ears, 0.04f);
  d = smoothMin(d, s.arms, 0.06f);
  d = smoothMin(d, s.legs, 0.06f);
  d = std::min(d, s.eyes); // eyes and nose are sewn on: sharp seams
  d = std::min(d, s.nose);
  return d;
}

class BearMaterial final : public Material {
public:
  Surface at(Vec3 p, Vec3 n) const override {
    const Parts s = parts(p);
    Surface out;
    if (s.eyes < 0.01f || s.nose < 0.01f) { // glass eyes and a stitched nose: dark and glossy
      out.albedo = {0.01f, 0.008f, 0.008f};
      out.f0 = 0.05f;
      out.alpha = 0.08f;
      out.normal = n;
      return out;
    }
    const Vec3 fur = srgbToLinear({0.55f, 0.36f, 0.20f}), tan = srgbToLinear({0.80f, 0.66f, 0.48f});
    const bool light = s.snout < 0.015f || (s.ears < 0.02f && p.z > 0.02f) ||
                       (s.body < 0.02f && p.z > 0.2f && (p.x / 0.2f) * (p.x / 0.2f) + ((p.y + 0.32f) / 0.22f) * ((p.y + 0.32f) / 0.22f) < 1);
    // Fur: fibre-scale albedo variation and a bumped normal from the same noise.
    const float k = 45.0f, e = 0.004f;
    const float f = fractalNoise(p * k, 2);
    const Vec3 grad = Vec3{fractalNoise((p + Vec3{e, 0, 0}) * k, 2) - f, fractalNoise((p + Vec3{0, e, 0}) * k, 2) - f,
                           fractalNoise((p + Vec3{0, 0, e}) * k, 2) - f} /
                      e;
    const Vec3 tangential = grad - n * dot(grad, n);
    out.normal = normalize(n - tangential * 0.012f);
    out.albedo = (light ? tan : fur) * (0.75f + 0.45f * f);
    out.albedo = vmin(out.albedo, Vec3{1, 1, 1});
    out.f0 = 0.03f;
    out.alpha = 0.8f;
    out.sheen = 0.6f;
    return out;
  }

  nlohmann::json describe() const override {
    return {{"object", "bear"},
            {"regions",
             {{{"name", "fur"}, {"albedo_srgb", {0.55, 0.36, 0.20}}, {"f0", 0.03}, {"alpha", 0.8}, {"sheen", 0.6},
               {"pattern", "albedo x (0.75 + 0.45 fractal noise(45 p)); normal bumped by the same noise"}},
              {{"name", "light fur"}, {"where", "snout, inner ears, belly"}, {"albedo_srgb", {0.80, 0.66, 0.48}},
               {"f0", 0.03}, {"alpha", 0.8}, {"sheen", 0.6}},
              {{"name", "eyes and nose"}, {"albedo_srgb", {0.1, 0.09, 0.09}}, {"f0", 0.05}, {"alpha", 0.08}}}}};
  }
};

} // namespace

Object makeBear(int triangles) {
  // Polygonise at about three times the target, then decimate: marching tetrahedra gives about
  // 9 triangles per cell^2 of this surface's area (~5.2 units^2).
  constexpr float kArea = 5.2f, kTrianglesPerCell2 = 9.0f;
  const float cell = std::sqrt(kTrianglesPerCell2 * kArea / (3.0f * float(triangles)));
  Object o;
  o.name = "bear";
  const Mesh dense = polygonize(bearSdf, {-0.75f, -0.95f, -0.5f}, {0.75f, 0.85f, 0.62f}, cell);
  o.mesh = decimate(dense, triangles);
  o.material = std::make_shared<BearMaterial>();
  o.creaseDeg = 60;
  return o;
}

} // namespace btfx::capture
