#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "texel_lattice.h"

// The decode path's fragment pass, the paper's texture synthesis (5.1): at each of the triangle's
// corners, the nine-sample blend of decoded textures; across the triangle, the Gouraud-style blend of
// the three with the texture coordinates (0,0), (1,0), (0,1) at corners 0, 1, 2; texels looked up on
// the triangle's lattice with linear interpolation between lattice points.
layout(std430, set = 0, binding = 2) readonly buffer Samples { TriangleSamples samples[]; };
layout(std430, set = 0, binding = 3) readonly buffer Cache { float cache[]; }; // [slot][channel][texel]
layout(push_constant) uniform Constants { BtfModelConstants pc; };

layout(location = 0) flat in uint inTriangle;
layout(location = 1) in vec3 inBary;
layout(location = 0) out vec4 outColor;

void main() {
  LatticePoint p = latticePoint(inBary.yz, pc.side);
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
        color[ch] += weight * dot(p.weight, vec3(cache[o + p.texel.x], cache[o + p.texel.y], cache[o + p.texel.z]));
      }
    }
  }
  if (pc.channels == 1u) color = vec3(color.r);
  outColor = codesToLinear(color);
}
