#include "capture/render/brdf.h"

#include <algorithm>
#include <cmath>

namespace btfx::capture {
namespace {

constexpr float kPi = 3.14159265358979f;

float pow5(float x) {
  const float x2 = x * x;
  return x2 * x2 * x;
}

} // namespace

Vec3 reflectedCosine(const Surface& s, Vec3 n, Vec3 v, Vec3 l) {
  const float nl = dot(n, l);
  if (nl <= 0) return {0, 0, 0};
  const float nv = std::max(dot(n, v), 1e-4f); // bumped normals may tilt just past the viewer
  const Vec3 h = normalize(v + l);
  const float nh = std::max(dot(n, h), 0.0f), vh = std::max(dot(v, h), 0.0f);

  // GGX distribution, height-correlated Smith visibility, Schlick Fresnel.
  const float a2 = std::max(s.alpha * s.alpha, 1e-6f);
  const float dDenom = nh * nh * (a2 - 1) + 1;
  const float d = a2 / (kPi * dDenom * dDenom);
  const float vis = 0.5f / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
  const float f = s.f0 + (1 - s.f0) * pow5(1 - vh);
  const float specular = d * vis * f;

  // Ashikhmin-Shirley diffuse: what the specular layer does not reflect, with reciprocity.
  const float diffuse = 28.0f / (23.0f * kPi) * (1 - s.f0) * (1 - pow5(1 - 0.5f * nl)) * (1 - pow5(1 - 0.5f * nv));

  // Charlie sheen (Estevez and Kulla 2017) with Neubelt's visibility; it takes its energy from the
  // diffuse term (weighted down by the same amount) so that the sum stays below one.
  float sheen = 0;
  if (s.sheen > 0) {
    constexpr float kSheenRoughness = 0.5f;
    const float sinH = std::sqrt(std::max(0.0f, 1 - nh * nh));
    const float dc = (2 + 1 / kSheenRoughness) * std::pow(sinH, 1 / kSheenRoughness) / (2 * kPi);
    // Cloth, not metal: the lobe fades as f0 grows so that a strong specular layer keeps the sum below one.
    sheen = s.sheen * (1 - s.f0) * (1 - s.f0) * dc / (4 * (nl + nv - nl * nv));
  }
  const float diffuseWeight = 1 - 0.3f * s.sheen;
  const Vec3 rho = s.albedo;
  return (rho * (diffuse * diffuseWeight) + rho * sheen + Vec3{specular, specular, specular}) * nl;
}

} // namespace btfx::capture
