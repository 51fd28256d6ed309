#pragma once
// A synthetic BTF for tests and the Table 2 benchmark, at the paper's sizes by default: 136 texels
// (a triangle of side 16), 12 x 3 view and 12 x 6 light directions at 30 degree steps. Each polygon has
// a textured albedo, a little bump, a Blinn-Phong specular lobe with a per-texel gloss mask, camera noise
// and 8-bit rounding, back-facing views missing, and blank (missing) textures on the diagonal where the
// lamp is occluded by the camera arc (paper Fig. 4).
#include <cstdint>

#include "format/polygon_textures.h"

namespace btfx::bench {

struct SyntheticBtfOptions {
  format::Grid grid{136, 12, 3, 12, 6};
  size_t channels = 3;
  uint64_t seed = 2002;
  double noiseSigma = 0.5;    // camera noise, in 8-bit levels
  double maxSpecular = 0.15;  // per-polygon specular strength is drawn from [0, maxSpecular]
  double textureContrast = 0.12; // albedo varies by this fraction about the polygon's colour
  double bump = 0.3;             // normal perturbation per unit of albedo-pattern gradient
  double misregistration = 0.0;  // per-view texture shift, in texels (paper: polygon localisation error)
  bool occludedDiagonal = true;
  bool quantize8 = true; // round to 0..255 like an 8-bit camera
  // Share of polygons on the silhouette with per-texel alpha (paper 5.2): a soft edge across the
  // triangle that moves with the view; the others get alpha 1. 0 = no alpha at all (alpha stays empty).
  double alphaFraction = 0;
};

// The synthetic lattice's first elevations (views 15, 45, 75; lights 10, 40, ... at 30 degree steps).
constexpr double kSyntheticViewElevationStartDeg = 15;
constexpr double kSyntheticLightElevationStartDeg = 10;

// The textures of polygon `index`; the same (options, index) always gives the same data.
format::PolygonTextures syntheticPolygon(const SyntheticBtfOptions& options, uint64_t index);

} // namespace btfx::bench
