// GLSL: a polygon's texel lattice (shared with acquisition, acquire/): row r in [0, n), column c in
// [0, n - r); texel index r n - r (r - 1) / 2 + c at texture coordinates (s0, s1) = (c, r) / (n - 1).
// Used by the fragment shaders to find the three lattice texels around a point and their weights, so
// that magnified texels interpolate instead of showing blocks.
#ifndef BTFX_SHADERS_TEXEL_LATTICE_H
#define BTFX_SHADERS_TEXEL_LATTICE_H

struct LatticePoint {
  uvec3 texel;  // three texel indices
  vec3 weight;  // their weights, summing to 1
};

uint texelIndex(uint side, uint r, uint c) { return r * side - (r * (r - 1u)) / 2u + c; }

// s = (s0, s1), the texture coordinates of corners 1 and 2's weights; side = n.
LatticePoint latticePoint(vec2 s, uint side) {
  LatticePoint p;
  if (side < 2u) { p.texel = uvec3(0u); p.weight = vec3(1, 0, 0); return p; }
  float last = float(side - 1u);
  s = clamp(s, 0.0, 1.0);
  float x = s.x * last, y = s.y * last;
  if (x + y > last) { float k = last / (x + y); x *= k; y *= k; }
  uint r = min(uint(floor(y)), side - 2u);
  uint c = min(uint(floor(x)), side - 2u - r);
  float fx = x - float(c), fy = y - float(r);
  if (fx + fy <= 1.0) {
    p.texel = uvec3(texelIndex(side, r, c), texelIndex(side, r, c + 1u), texelIndex(side, r + 1u, c));
    p.weight = vec3(1.0 - fx - fy, fx, fy);
  } else {
    p.texel = uvec3(texelIndex(side, r + 1u, c + 1u), texelIndex(side, r, c + 1u), texelIndex(side, r + 1u, c));
    p.weight = vec3(fx + fy - 1.0, 1.0 - fy, 1.0 - fx);
  }
  return p;
}

// A lum/chroma model's colour (compress/colour_space.h) back to RGB: the orthonormal turn's transpose.
vec3 lumChromaToRgb(vec3 y) {
  const float a = 0.57735026919, b = 0.70710678119, c = 0.40824829046; // 1/sqrt3, 1/sqrt2, 1/sqrt6
  return vec3(a * y.x + b * y.y + c * y.z, a * y.x - b * y.y + c * y.z, a * y.x - 2.0 * c * y.z);
}

float srgbToLinear(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

// Samples are camera codes (8-bit sRGB, 0..255); the frame is linear.
vec4 codesToLinear(vec3 codes) {
  vec3 c = clamp(codes / 255.0, 0.0, 1.0);
  return vec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), 1.0);
}

#endif
