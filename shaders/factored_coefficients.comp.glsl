#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "model_terms.h"

// The factored path's per-frame work: decoding is linear in the condition, so the nine-sample blend at
// a triangle corner can be applied to each term's condition factor instead of to decoded textures. One
// invocation per channel tensor writes, for each term k and corner m, the blended condition factor
// (times the texel mode's scale), and the blended DC; factored.frag.glsl sums K terms per fragment.
layout(local_size_x = BTFX_DECODE_GROUP) in;

layout(std430, set = 0, binding = 0) readonly buffer Tensors { ModelTensor tensors[]; }; // [polygon * channels + c]
layout(std430, set = 0, binding = 2) readonly buffer Conditions { TriangleConditions conditions[]; };
layout(set = 0, binding = 3, rgba32f) writeonly uniform imageBuffer coefficients; // [offset + k]: corners in xyz
layout(push_constant) uniform Constants { FactorConstants pc; };

void main() {
  uint tensor = gl_GlobalInvocationID.x;
  if (tensor >= pc.polygons * pc.channels) return;
  Int16Array q = modelNumbers(pc.factorsLo, pc.factorsHi);
  ModelTensor e = tensors[tensor];
  TriangleConditions tc = conditions[tensor / pc.channels];
  uint lights = pc.lightTheta * pc.lightPhi, terms = e.terms, out0 = e.coefficientOffset;
  vec4 dc = vec4(0.0);
  for (uint corner = 0u; corner < 3u; ++corner) {
    for (uint n = 0u; n < 9u; ++n) {
      uint s = corner * 9u + n;
      float w = tc.weight[s];
      if (w != 0.0) dc[corner] += w * textureDc(q, e, tc.texture[s]);
    }
  }
  imageStore(coefficients, int(out0 + terms), dc);
  for (uint k = 0u; k < terms; ++k) {
    float texelScale = f[e.scaleOffset + terms + k] * kInvQuant;
    vec4 corners = vec4(0.0);
    for (uint corner = 0u; corner < 3u; ++corner) {
      float sum = 0.0;
      for (uint n = 0u; n < 9u; ++n) {
        uint s = corner * 9u + n;
        float w = tc.weight[s];
        if (w == 0.0) continue;
        uint texture = tc.texture[s];
        TermModes m = termModes(e, pc.texels, pc.views, pc.lightTheta, pc.lightPhi, texture / lights, texture % lights);
        sum += w * conditionFactor(q, m, k);
      }
      corners[corner] = sum * texelScale;
    }
    imageStore(coefficients, int(out0 + k), corners);
  }
}
