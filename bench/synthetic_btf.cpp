#include "bench/synthetic_btf.h"
#include "format/texel_lattice.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btfx::bench {
using namespace format;
namespace {

struct Rng {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double range(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double gaussian() { // Box-Muller
    const double u = std::max(uniform(), 1e-300), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
  }
};

struct Vec3 {
  double x, y, z;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot3(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 unit(Vec3 a) { return (1.0 / std::sqrt(dot3(a, a))) * a; }
Vec3 direction(double azimuthDeg, double elevationDeg) {
  const double t = azimuthDeg * std::numbers::pi / 180, p = elevationDeg * std::numbers::pi / 180;
  return {std::cos(p) * std::cos(t), std::cos(p) * std::sin(t), std::sin(p)};
}

constexpr double kStepDeg = 30.0;      // the paper's sampling interval
constexpr double kViewElev0 = kSyntheticViewElevationStartDeg;   // view elevations 15, 45, 75
constexpr double kLightElev0 = kSyntheticLightElevationStartDeg; // light elevations 10, 40, ..., 160 (over the zenith)
constexpr double kAmbient = 0.08;      // light reaching shadowed texels
constexpr double kDiffuseScale = 190;  // 8-bit levels for a white texel lit head-on
constexpr double kSpecularScale = 255; // 8-bit levels of a full highlight

// A silhouette polygon's alpha: an edge at a view-dependent offset, 1.5 texels soft, alpha 8-bit rounded.
void addAlpha(const SyntheticBtfOptions& o, uint64_t index, size_t side, PolygonTextures& p) {
  const Grid& g = p.grid;
  p.alpha.assign(g.textures() * g.texels, 1.0f);
  Rng rng{o.seed * 0x9E3779B97F4A7C15ULL + index * 0x2545F4914F6CDD1DULL + 7};
  if (rng.uniform() >= o.alphaFraction) return;
  const double edgeAngle = rng.range(0, 2 * std::numbers::pi), edgeAz = rng.range(0, 360);
  for (size_t view = 0; view < g.views(); ++view) {
    const double az = double(view / g.viewPhi) * kStepDeg - edgeAz;
    const double offset = 0.45 + 0.25 * std::cos(az * std::numbers::pi / 180);
    std::vector<float> a(g.texels);
    for (size_t i = 0, row = 0, col = 0; i < g.texels; ++i) {
      const double s = (double(col) + 0.5) / double(side), t = (double(row) + 0.5) / double(side);
      const double d = (s * std::cos(edgeAngle) + t * std::sin(edgeAngle) - offset) * double(side) / 1.5;
      a[i] = float(std::round(std::clamp(0.5 + d, 0.0, 1.0) * 255) / 255);
      if (++col > row) {
        col = 0;
        ++row;
      }
    }
    for (size_t light = 0; light < g.lights(); ++light)
      std::copy(a.begin(), a.end(), p.alpha.begin() + std::ptrdiff_t((view * g.lights() + light) * g.texels));
  }
}

} // namespace

PolygonTextures syntheticPolygon(const SyntheticBtfOptions& o, uint64_t index) {
  const Grid& g = o.grid;
  PolygonTextures p;
  p.grid = g;
  p.channels = o.channels;
  p.values.assign(o.channels * g.textures() * g.texels, 0.0f);
  p.present.assign(g.textures(), 1);
  Rng rng{o.seed * 0x2545F4914F6CDD1DULL + index * 0x9E3779B97F4A7C15ULL + 1};

  // Per-polygon material and orientation.
  const double tilt = rng.range(0, 30), tiltAzimuth = rng.range(0, 360);
  const Vec3 normal = direction(tiltAzimuth, 90 - tilt);
  double base[3];
  for (double& b : base) b = rng.range(0.25, 0.95);
  const double specular = rng.range(0, o.maxSpecular);
  const double shininess = rng.range(8, 40);
  double freq[3][2], phase[3];
  for (int k = 0; k < 3; ++k) {
    freq[k][0] = rng.range(-9, 9);
    freq[k][1] = rng.range(-9, 9);
    phase[k] = rng.range(0, 6.3);
  }

  // Per-view texel albedo pattern (shifted by the misregistration), gloss mask and bumped normal.
  const size_t side = std::max<size_t>(triangleSide(g.texels), 1);
  std::vector<double> pattern(g.views() * g.texels), gloss(g.texels);
  std::vector<Vec3> normals(g.texels);
  std::vector<double> shift(2 * g.views());
  // Smooth in the view direction (paper: errors continuous along the parameter space).
  const double phaseX = rng.range(0, 6.3), phaseY = rng.range(0, 6.3);
  for (size_t view = 0; view < g.views(); ++view) {
    const double az = double(view / g.viewPhi) * kStepDeg * std::numbers::pi / 180;
    const double el = (kViewElev0 + double(view % g.viewPhi) * kStepDeg) * std::numbers::pi / 180;
    shift[2 * view] = o.misregistration * std::cos(el) * std::cos(az + phaseX) / double(side);
    shift[2 * view + 1] = o.misregistration * std::cos(el) * std::sin(az + phaseY) / double(side);
  }
  for (size_t i = 0, row = 0, col = 0; i < g.texels; ++i) {
    const double s = (double(col) + 0.5) / double(side), t = (double(row) + 0.5) / double(side);
    for (size_t view = 0; view < g.views(); ++view) {
      double v = 0;
      for (int k = 0; k < 3; ++k)
        v += std::sin(freq[k][0] * (s + shift[2 * view]) + freq[k][1] * (t + shift[2 * view + 1]) + phase[k]) / 3;
      pattern[view * g.texels + i] = v;
    }
    double v = 0, dx = 0, dy = 0;
    for (int k = 0; k < 3; ++k) {
      const double arg = freq[k][0] * s + freq[k][1] * t + phase[k];
      v += std::sin(arg) / 3;
      dx += freq[k][0] * std::cos(arg) / 3;
      dy += freq[k][1] * std::cos(arg) / 3;
    }
    gloss[i] = v > 0.1 ? 1.0 : 0.3;
    normals[i] = unit(normal + o.bump * Vec3{dx, dy, 0});
    if (++col > row) {
      col = 0;
      ++row;
    }
  }

  for (size_t vt = 0; vt < g.viewTheta; ++vt)
    for (size_t vp = 0; vp < g.viewPhi; ++vp) {
      const Vec3 view = direction(double(vt) * kStepDeg, kViewElev0 + double(vp) * kStepDeg);
      const bool visible = dot3(view, normal) > 0.1;
      for (size_t lt = 0; lt < g.lightTheta; ++lt)
        for (size_t lp = 0; lp < g.lightPhi; ++lp) {
          const size_t tex = ((vt * g.viewPhi + vp) * g.lightTheta + lt) * g.lightPhi + lp;
          const bool occluded = o.occludedDiagonal && lt == vt && lp == vp;
          if (!visible || occluded) {
            p.present[tex] = 0;
            continue;
          }
          const Vec3 light = direction(double(lt) * kStepDeg, kLightElev0 + double(lp) * kStepDeg);
          const Vec3 half = unit(view + light);
          for (size_t i = 0; i < g.texels; ++i) {
            const double nl = std::max(dot3(normals[i], light), 0.0);
            // The highlight follows the polygon's normal (the bump is finer than the lobe's footprint).
            const double nh = std::max(dot3(normal, half), 0.0);
            const double spec = nl > 0 ? specular * gloss[i] * std::pow(nh, shininess) : 0.0;
            for (size_t c = 0; c < o.channels; ++c) {
              const double albedo = base[c % 3] * (1 + o.textureContrast * pattern[(vt * g.viewPhi + vp) * g.texels + i]);
              double value = kDiffuseScale * albedo * (kAmbient + nl) + kSpecularScale * spec;
              value += o.noiseSigma * rng.gaussian();
              if (o.quantize8) value = std::clamp(std::round(value), 0.0, 255.0);
              p.values[(c * g.textures() + tex) * g.texels + i] = float(value);
            }
          }
        }
    }
  if (o.alphaFraction > 0) addAlpha(o, index, side, p);
  return p;
}

} // namespace btfx::bench
