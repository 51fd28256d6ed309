#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// The paper's texture synthesis (5.1) per fragment: at each of the triangle's corners, the nine-sample
// blend of decoded textures; across the triangle, the Gouraud-style blend of the three with the texture
// coordinates (0,0), (1,0), (0,1) at corners 0, 1, 2. Texels are looked up on the triangle's lattice with
// linear interpolation between lattice points.
// Texel lattice (shared with acquisition): row r in [0, n), column c in [0, n - r); texel index
// r n - r (r - 1) / 2 + c at texture coordinates (s0, s1) = (c, r) / (n - 1).
layout(std430, set = 0, binding = 2) readonly buffer Samples { TriangleSamples samples[]; };
layout(std430, set = 0, binding = 3) readonly buffer Cache { float cache[]; }; // [slot][channel][texel]
layout(push_constant) uniform Constants { BtfModelConstants pc; };

layout(location = 0) flat in uint inTriangle;
layout(location = 1) in vec3 inBary;
layout(location = 0) out vec4 outColor;

uint texelIndex(uint r, uint c) { return r * pc.side - (r * (r - 1u)) / 2u + c; }

float srgbToLinear(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

void main() {
  float last = float(pc.side - 1u);
  vec2 s = clamp(inBary.yz, 0.0, 1.0);
  float x = s.x * last, y = s.y * last;
  if (x + y > last) { float k = last / (x + y); x *= k; y *= k; }
  uint r = min(uint(floor(y)), pc.side >= 2u ? pc.side - 2u : 0u);
  uint c = min(uint(floor(x)), pc.side >= 2u + r ? pc.side - 2u - r : 0u);
  float fx = x - float(c), fy = y - float(r);
  // The three lattice texels around (x, y) and their weights.
  uint t0, t1, t2;
  vec3 w;
  if (pc.side < 2u) { t0 = t1 = t2 = 0u; w = vec3(1, 0, 0); }
  else if (fx + fy <= 1.0) { t0 = texelIndex(r, c); t1 = texelIndex(r, c + 1u); t2 = texelIndex(r + 1u, c); w = vec3(1.0 - fx - fy, fx, fy); }
  else { t0 = texelIndex(r + 1u, c + 1u); t1 = texelIndex(r, c + 1u); t2 = texelIndex(r + 1u, c); w = vec3(fx + fy - 1.0, 1.0 - fy, 1.0 - fx); }

  TriangleSamples ts = samples[inTriangle];
  vec3 color = vec3(0.0);
  for (uint corner = 0u; corner < 3u; ++corner) {
    float b = inBary[corner];
    for (uint n = 0u; n < 9u; ++n) {
      uint e = corner * 9u + n;
      float weight = ts.weight[e / 4u][e % 4u] * b;
      if (weight == 0.0) continue;
      uint base = ts.slot[e / 4u][e % 4u] * pc.channels * pc.texels;
      for (uint ch = 0u; ch < min(pc.channels, 3u); ++ch) {
        uint o = base + ch * pc.texels;
        color[ch] += weight * (w.x * cache[o + t0] + w.y * cache[o + t1] + w.z * cache[o + t2]);
      }
    }
  }
  if (pc.channels == 1u) color = vec3(color.r);
  // Samples are camera codes (8-bit sRGB, 0..255); the frame is linear.
  color = clamp(color / 255.0, 0.0, 1.0);
  outColor = vec4(srgbToLinear(color.r), srgbToLinear(color.g), srgbToLinear(color.b), 1.0);
}
