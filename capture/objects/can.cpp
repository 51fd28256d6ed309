// A can wrapped in shiny patterned paper (highly glossy: the paper is lacquered) with metal rims and a
// recessed lid.
#include <cmath>

#include "capture/objects/object.h"
#include "capture/objects/pattern.h"
#include "capture/objects/revolve.h"

namespace btfx::capture {
namespace {

constexpr float kRadius = 0.45f, kPaperHalfHeight = 0.53f;

class CanMaterial final : public Material {
public:
  CanMaterial() : text_(textMask("BTFX", 400, 120, 3)) {}

  Surface at(Vec3 p, Vec3 n) const override {
    Surface s;
    s.normal = n;
    const float r = std::hypot(p.x, p.z);
    if (r < kRadius - 2e-3f || std::abs(p.y) > kPaperHalfHeight) { // rims and lid: brushed tin
      s.albedo = {0, 0, 0};
      s.f0 = 0.85f;
      s.alpha = 0.12f;
      return s;
    }
    s.f0 = 0.06f;
    s.alpha = 0.05f;
    float u = std::atan2(p.x, p.z) / (2 * 3.14159265f) + 0.5f; // 0..1 around
    const Vec3 blue = srgbToLinear({0.08f, 0.16f, 0.55f}), gold = srgbToLinear({0.85f, 0.65f, 0.12f});
    const Vec3 white = srgbToLinear({0.92f, 0.92f, 0.9f}), red = srgbToLinear({0.75f, 0.1f, 0.12f});
    s.albedo = blue;
    const float stripe = u * 8 + p.y * 2.5f;
    if (stripe - std::floor(stripe) < 0.18f) s.albedo = gold;
    const float du = u * 24 - std::floor(u * 24) - 0.5f, dv = p.y * 10 - std::floor(p.y * 10) - 0.5f;
    if (du * du + dv * dv < 0.06f) s.albedo = white;
    if (std::abs(p.y) < 0.15f) { // a red band with the name printed twice around
      s.albedo = red;
      const float half = u * 2 - std::floor(u * 2);
      s.albedo = lerp(s.albedo, white, sampleMask(text_, half, (0.15f - p.y) / 0.3f));
    }
    return s;
  }

  nlohmann::json describe() const override {
    return {{"object", "can"},
            {"regions",
             {{{"name", "lacquered paper"}, {"where", "|y| < 0.53 on the side"}, {"f0", 0.06}, {"alpha", 0.05},
               {"pattern", "blue (0.08,0.16,0.55) with gold (0.85,0.65,0.12) diagonal stripes, white dots, red band "
                           "|y| < 0.15 with \"BTFX\" twice around (sRGB)"}},
              {{"name", "tin"}, {"where", "rims and lid"}, {"albedo_srgb", {0, 0, 0}}, {"f0", 0.85}, {"alpha", 0.12}}}}};
  }

private:
  cv::Mat text_;
};

} // namespace

Object makeCan(int triangles) {
  const std::vector<ProfilePoint> keys = {{0, -0.60f},          {0.41f, -0.60f},     {kRadius, -0.56f},
                                          {kRadius, -kPaperHalfHeight}, {kRadius, kPaperHalfHeight},
                                          {kRadius, 0.56f},     {0.42f, 0.60f},      {0.40f, 0.60f},
                                          {0.38f, 0.56f},       {0, 0.56f}};
  const float circumference = 2 * 3.14159265f * kRadius, length = profileLength(keys);
  auto lathe = [&](float spacing) {
    const int k = std::max(24, int(std::lround(circumference / spacing)));
    std::vector<float> az;
    for (int j = 0; j < k; ++j) az.push_back(360.0f * float(j) / float(k));
    return revolve(resampleProfile(keys, spacing), az);
  };
  // Square-ish cells, then one correction for the rings the corners add.
  float spacing = std::sqrt(2 * length * circumference / float(triangles));
  Mesh mesh = lathe(spacing);
  spacing *= std::sqrt(float(mesh.triangles.size()) / float(triangles));
  mesh = lathe(spacing);
  Object o;
  o.name = "can";
  o.mesh = std::move(mesh);
  o.material = std::make_shared<CanMaterial>();
  o.creaseDeg = 30;
  return o;
}

} // namespace btfx::capture
