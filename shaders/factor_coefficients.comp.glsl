#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_16bit_storage : require
#extension GL_EXT_shader_explicit_arithmetic_types_int16 : require
#include "layout.h"

// The factored path's per-frame work: decoding is linear in the condition, so the nine-sample blend at
// a triangle corner can be applied to each term's condition factor instead of to decoded textures. One
// invocation per channel tensor writes, for each term k and corner m, the blended condition factor
// (times the texel mode's scale), and the blended DC; btf_factored.frag.glsl sums K terms per fragment.
layout(local_size_x = BTFX_DECODE_GROUP) in;

layout(std430, set = 0, binding = 0) readonly buffer Tensors { ModelTensor tensors[]; }; // [polygon * channels + c]
layout(std430, set = 0, binding = 1) readonly buffer Floats { float f[]; };
layout(std430, set = 0, binding = 2) readonly buffer Conditions { TriangleConditions conditions[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Coefficients { float coefficients[]; };
layout(push_constant) uniform Constants { FactorConstants pc; };

#include "model_terms.h"

void main() {
  uint tensor = gl_GlobalInvocationID.x;
  if (tensor >= pc.polygons * pc.channels) return;
  ModelTensor e = tensors[tensor];
  TriangleConditions tc = conditions[tensor / pc.channels];
  uint lights = pc.lightTheta * pc.lightPhi, terms = e.header.y, out0 = e.dc.z;
  for (uint corner = 0u; corner < 3u; ++corner) {
    float dc = 0.0;
    for (uint n = 0u; n < 9u; ++n) {
      uint s = corner * 9u + n;
      float w = tc.weight[s / 4u][s % 4u];
      if (w != 0.0) dc += w * textureDc(e, tc.texture[s / 4u][s % 4u]);
    }
    coefficients[out0 + 3u * terms + corner] = dc;
  }
  for (uint k = 0u; k < terms; ++k) {
    float texelScale = f[e.header.w + terms + k] * kInvQuant;
    for (uint corner = 0u; corner < 3u; ++corner) {
      float sum = 0.0;
      for (uint n = 0u; n < 9u; ++n) {
        uint s = corner * 9u + n;
        float w = tc.weight[s / 4u][s % 4u];
        if (w == 0.0) continue;
        uint texture = tc.texture[s / 4u][s % 4u];
        TermModes m = termModes(e, pc.texels, pc.views, pc.lightTheta, pc.lightPhi, texture / lights, texture % lights);
        sum += w * conditionFactor(m, k);
      }
      coefficients[out0 + 3u * k + corner] = sum * texelScale;
    }
  }
}
