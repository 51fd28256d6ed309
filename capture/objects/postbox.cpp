// The toy post box of the paper's Fig. 4: a red cylinder on a black plinth under a domed cap, a letter slot
// recessed into the front (azimuth 0, toward the cameras at turntable index 0), "POST" and a postal mark
// printed below it. Glossy paint.
#include <algorithm>
#include <cmath>

#include "capture/objects/object.h"
#include "capture/objects/pattern.h"
#include "capture/objects/revolve.h"

namespace btfx::capture {
namespace {

constexpr float kBodyRadius = 0.48f;
constexpr float kPlinthTop = -0.68f, kBodyTop = 0.40f;
constexpr float kSlotLow = 0.22f, kSlotHigh = 0.30f, kSlotHalfDeg = 22.0f, kSlotDepth = 0.05f;
// The slot walls: an inner ring this close to the rim gives them a near-vertical face.
constexpr float kWallDy = 0.004f, kWallDeg = 1.0f;
constexpr float kTextLow = -0.32f, kTextHigh = 0.04f, kTextHalfDeg = 42.0f;

float signedAzimuth(Vec3 p) { return std::atan2(p.x, p.z) * 180.0f / 3.14159265f; }

class PostBoxMaterial final : public Material {
public:
  PostBoxMaterial() : text_(textMask("POST", 480, 160, 3)) {}

  Surface at(Vec3 p, Vec3 n) const override {
    Surface s;
    s.normal = n;
    s.f0 = 0.045f;
    s.alpha = 0.18f;
    const float theta = signedAzimuth(p), r = std::hypot(p.x, p.z);
    const Vec3 red = srgbToLinear({0.78f, 0.07f, 0.05f}), white = srgbToLinear({0.9f, 0.9f, 0.88f});
    // Worn paint: a gentle low-frequency variation.
    s.albedo = red * (0.92f + 0.16f * fractalNoise(p * 6.0f, 3));
    if (p.y < kPlinthTop + 1e-3f) {
      s.albedo = srgbToLinear({0.06f, 0.06f, 0.07f});
      s.alpha = 0.25f;
    } else if (p.y > kSlotLow - 1e-3f && p.y < kSlotHigh + 1e-3f && std::abs(theta) < kSlotHalfDeg + 0.1f &&
               r < kBodyRadius - 0.5f * kSlotDepth) {
      s.albedo = {0.01f, 0.01f, 0.01f}; // inside of the slot: black, matte
      s.alpha = 0.6f;
    } else if (p.y < kBodyTop && r > kBodyRadius - 0.01f) {
      float ink = 0;
      if (std::abs(theta) < kTextHalfDeg && p.y > kTextLow && p.y < kTextHigh)
        ink = sampleMask(text_, (theta + kTextHalfDeg) / (2 * kTextHalfDeg), (kTextHigh - p.y) / (kTextHigh - kTextLow));
      // The postal mark: two bars and a stem.
      const bool bar = std::abs(theta) < 8 && ((p.y > 0.165f && p.y < 0.18f) || (p.y > 0.135f && p.y < 0.15f));
      const bool stem = std::abs(theta) < 1.6f && p.y > 0.07f && p.y < 0.15f;
      if (bar || stem) ink = 1;
      s.albedo = lerp(s.albedo, white, ink);
    }
    return s;
  }

  nlohmann::json describe() const override {
    return {{"object", "postbox"},
            {"regions",
             {{{"name", "red paint"}, {"albedo_srgb", {0.78, 0.07, 0.05}}, {"f0", 0.045}, {"alpha", 0.18},
               {"pattern", "albedo x (0.92 + 0.16 fractal noise(6 p))"}},
              {{"name", "plinth"}, {"where", "y < -0.68"}, {"albedo_srgb", {0.06, 0.06, 0.07}}, {"f0", 0.045}, {"alpha", 0.25}},
              {{"name", "slot interior"}, {"where", "0.22 < y < 0.30, |azimuth| < 22 deg, recessed"},
               {"albedo_srgb", {0.1, 0.1, 0.1}}, {"f0", 0.045}, {"alpha", 0.6}},
              {{"name", "white print"}, {"where", "\"POST\" for -0.32 < y < 0.04, |azimuth| < 42 deg; postal mark above"},
               {"albedo_srgb", {0.9, 0.9, 0.88}}, {"f0", 0.045}, {"alpha", 0.18}}}}};
  }

private:
  cv::Mat text_;
};

} // namespace

Object makePostBox(int triangles) {
  std::vector<ProfilePoint> keys = {{0, -0.78f}, {0.54f, -0.78f}, {0.54f, kPlinthTop}, {kBodyRadius, kPlinthTop},
                                    {kBodyRadius, kSlotLow}, {kBodyRadius, kSlotLow + kWallDy},
                                    {kBodyRadius, kSlotHigh - kWallDy}, {kBodyRadius, kSlotHigh},
                                    {kBodyRadius, kBodyTop}, {0.56f, kBodyTop}, {0.56f, 0.48f}};
  for (int i = 1; i <= 12; ++i) { // the dome: a quarter ellipse
    const float t = float(i) / 12.0f * 1.5707963f;
    keys.push_back({i == 12 ? 0.0f : 0.56f * std::cos(t), 0.48f + 0.24f * std::sin(t)});
  }
  // Square-ish cells: triangles = 2 (profile / spacing) (circumference / spacing); one correction for
  // the rings the corners and the slot add.
  const float circumference = 2 * 3.14159265f * kBodyRadius, length = profileLength(keys);
  auto lathe = [&](float spacing) {
    const int k = std::max(24, int(std::lround(circumference / spacing)));
    std::vector<float> az;
    const float slotEdges[4] = {360 - kSlotHalfDeg, 360 - kSlotHalfDeg + kWallDeg, kSlotHalfDeg - kWallDeg, kSlotHalfDeg};
    for (int j = 0; j < k; ++j) {
      const float a = 360.0f * float(j) / float(k);
      bool near = false;
      for (float e : slotEdges) near |= std::abs(a - e) < 0.3f * 360.0f / float(k);
      if (!near) az.push_back(a);
    }
    az.insert(az.end(), slotEdges, slotEdges + 4);
    std::sort(az.begin(), az.end());
    auto recess = [](float thetaDeg, float y) {
      const float t = thetaDeg > 180 ? thetaDeg - 360 : thetaDeg;
      const bool inside = std::abs(t) < kSlotHalfDeg - 0.5f * kWallDeg && y > kSlotLow + 0.5f * kWallDy &&
                          y < kSlotHigh - 0.5f * kWallDy;
      return inside ? kSlotDepth : 0.0f;
    };
    return revolve(resampleProfile(keys, spacing), az, recess);
  };
  float spacing = std::sqrt(2 * length * circumference / float(triangles));
  Mesh mesh = lathe(spacing);
  spacing *= std::sqrt(float(mesh.triangles.size()) / float(triangles));
  mesh = lathe(spacing);
  Object o;
  o.name = "postbox";
  o.mesh = std::move(mesh);
  o.material = std::make_shared<PostBoxMaterial>();
  return o;
}

} // namespace btfx::capture
