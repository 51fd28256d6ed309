#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_16bit_storage : require
#extension GL_EXT_shader_explicit_arithmetic_types_int16 : require
#include "layout.h"
#include "texel_lattice.h"

// The factored path's fragment pass: the same picture as btf_model.frag.glsl, summed in the other
// order. factor_coefficients.comp.glsl has blended each term's condition factor over the nine samples
// of every corner; here the corners are blended with the Gouraud weights and each of the K terms is
// multiplied by the texel mode interpolated on the triangle's lattice. Cost grows with K; no cache.
// Alpha modulates each sample's weight by a second expansion, which does not factor: this path draws
// opaque (the decode path does the paper's alpha blend).
layout(std430, set = 0, binding = 2) readonly buffer Tensors { ModelTensor tensors[]; }; // [polygon * channels + c]
layout(std430, set = 0, binding = 3) readonly buffer Coefficients { float coefficients[]; };
layout(push_constant) uniform Constants { BtfModelConstants pc; };
#include "model_factors.h"

layout(location = 0) flat in uint inTriangle;
layout(location = 1) in vec3 inBary;
layout(location = 0) out vec4 outColor;

void main() {
  LatticePoint p = latticePoint(inBary.yz, pc.side);
  vec3 color = vec3(0.0);
  for (uint ch = 0u; ch < min(pc.channels, 3u); ++ch) {
    ModelTensor e = tensors[inTriangle * pc.stride + ch];
    uint terms = e.header.y, texels0 = e.header.z, o = e.dc.z;
    float sum = dot(inBary, vec3(coefficients[o + 3u * terms], coefficients[o + 3u * terms + 1u],
                                 coefficients[o + 3u * terms + 2u]));
    for (uint k = 0u; k < terms; ++k) {
      uint c = o + 3u * k, t = texels0 + k * pc.texels;
      float coefficient = dot(inBary, vec3(coefficients[c], coefficients[c + 1u], coefficients[c + 2u]));
      sum += coefficient * dot(p.weight, vec3(float(Q(t + p.texel.x)), float(Q(t + p.texel.y)), float(Q(t + p.texel.z))));
    }
    color[ch] = sum;
  }
  if (pc.channels == 1u) color = vec3(color.r);
  if (pc.colourSpace == BTFX_COLOUR_LUM_CHROMA) color = lumChromaToRgb(color);
  outColor = codesToLinear(color);
}
