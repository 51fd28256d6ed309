#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "draw_constants.h"
#include "model_factors.h"
#include "texel_lattice.h"

// The factored path's fragment pass: the same picture as decode.frag.glsl, summed in the other
// order. factored_coefficients.comp.glsl has blended each term's condition factor over the nine samples
// of every corner; here the corners are blended with the Gouraud weights and each of the K terms is
// multiplied by the texel mode interpolated on the triangle's lattice. Cost grows with K; no cache.
// Alpha modulates each sample's weight by a second expansion, which does not factor: this path draws
// opaque (the decode path does the paper's alpha blend).
layout(std430, set = 0, binding = 2) readonly buffer Tensors { ModelTensor tensors[]; }; // [polygon * channels + c]
layout(set = 0, binding = 3) uniform samplerBuffer coefficients; // [offset + k]: the three corners in xyz
#define BTFX_SHADOW_ATLAS_BINDING 4
#include "shadow.h"
// Shadows other objects cast on this one under the draw's light (the captured textures hold its own).
layout(std140, set = 0, binding = 5) uniform Shadow { BtfShadow shadow; };

layout(location = 0) flat in uint inTriangle;
layout(location = 1) in vec3 inBary;
layout(location = 2) in vec3 inShadow; // the shadow-map coordinate (factored.vert.glsl)
layout(location = 0) out vec4 outColor;

void main() {
  LatticePoint p = latticePoint(inBary.yz, pc.side);
  Int16Array q = modelNumbers(pc.factorsLo, pc.factorsHi);
  vec3 color = vec3(0.0);
  for (uint ch = 0u; ch < min(pc.channels, 3u); ++ch) {
    ModelTensor e = tensors[inTriangle * pc.stride + ch];
    uint terms = e.terms, texels0 = e.factorOffset, o = e.coefficientOffset;
    float sum = dot(inBary, texelFetch(coefficients, int(o + terms)).xyz);
    for (uint k = 0u; k < terms; ++k) {
      uint t = texels0 + k * texelRowStride(pc.texels);
      float coefficient = dot(inBary, texelFetch(coefficients, int(o + k)).xyz);
      sum += coefficient *
             dot(p.weight, vec3(float(q.v[t + p.texel.x]), float(q.v[t + p.texel.y]), float(q.v[t + p.texel.z])));
    }
    color[ch] = sum;
  }
  if (pc.channels == 1u) color = vec3(color.r);
  if (pc.colourSpace == BTFX_COLOUR_LUM_CHROMA) color = lumChromaToRgb(color);
  outColor = codesToLinear(color);
  outColor.rgb *= pc.tint.rgb * shadowVisibility(shadow.lookup, inShadow);
}
