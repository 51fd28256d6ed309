#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "texel_lattice.h"

// The decode path's fragment pass, the paper's texture synthesis (5.1): at each of the triangle's
// corners, the nine-sample blend of decoded textures; across the triangle, the Gouraud-style blend of
// the three with the texture coordinates (0,0), (1,0), (0,1) at corners 0, 1, 2; texels looked up on
// the triangle's lattice with linear interpolation between lattice points. With alpha (paper 5.2), each
// sample's weight is multiplied by its alpha at the texel and the colour divided by the sum of the
// modulated weights, so background captured at the contour never bleeds in; the fragment's alpha is the
// modulated weights' share, blended over what the frame holds.
layout(std430, set = 0, binding = 2) readonly buffer Samples { TriangleSamples samples[]; };
layout(std430, set = 0, binding = 3) readonly buffer Cache { float cache[]; }; // [slot][channel][texel]
layout(push_constant) uniform Constants { BtfModelConstants pc; };

layout(location = 0) flat in uint inTriangle;
layout(location = 1) in vec3 inBary;
layout(location = 0) out vec4 outColor;

void main() {
  LatticePoint p = latticePoint(inBary.yz, pc.side);
  TriangleSamples ts = samples[inTriangle];
  bool useAlpha = pc.alphaChannel != BTFX_NO_ALPHA;
  vec3 color = vec3(0.0);
  float total = 0.0, covered = 0.0;
  uint count = ts.slot[6].w;
  for (uint e = 0u; e < count; ++e) {
    {
      float weight = dot(ts.weight[e].xyz, inBary);
      if (weight == 0.0) continue;
      uint base = ts.slot[e / 4u][e % 4u] * pc.stride * pc.texels;
      total += weight;
      if (useAlpha) {
        uint o = base + pc.alphaChannel * pc.texels;
        weight *= clamp(dot(p.weight, vec3(cache[o + p.texel.x], cache[o + p.texel.y], cache[o + p.texel.z])), 0.0, 1.0);
        covered += weight;
      }
      for (uint ch = 0u; ch < min(pc.channels, 3u); ++ch) {
        uint o = base + ch * pc.texels;
        color[ch] += weight * dot(p.weight, vec3(cache[o + p.texel.x], cache[o + p.texel.y], cache[o + p.texel.z]));
      }
    }
  }
  if (pc.channels == 1u) color = vec3(color.r);
  if (!useAlpha) {
    outColor = codesToLinear(color);
  } else {
    outColor = codesToLinear(covered > 0.0 ? color / covered : vec3(0.0));
    outColor.a = total > 0.0 ? covered / total : 0.0;
  }
}
