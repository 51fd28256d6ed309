#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// Decodes textures from a texel basis and per-condition coefficients, the form every btfx method
// (SVD, TPE, Tucker) reduces to: out[c][t] = dc[c] + sum_k coefficients[c][k] * basis[k][t].
layout(local_size_x = BTFX_DECODE_GROUP) in;

layout(std430, set = 0, binding = 0) readonly buffer Basis { float basis[]; };               // [term][texel]
layout(std430, set = 0, binding = 1) readonly buffer Coefficients { float coefficients[]; }; // [condition][term]
layout(std430, set = 0, binding = 2) readonly buffer Dc { float dc[]; };                     // [condition]
layout(std430, set = 0, binding = 3) writeonly buffer Texels { float texels[]; };            // [condition][texel]
layout(push_constant) uniform Constants { DecodeConstants pc; };

void main() {
  uint t = gl_GlobalInvocationID.x;
  uint c = gl_GlobalInvocationID.y;
  if (t >= pc.texelCount || c >= pc.conditionCount) return;
  float sum = dc[c];
  for (uint k = 0; k < pc.termCount; ++k)
    sum += coefficients[c * pc.termCount + k] * basis[k * pc.texelCount + t];
  texels[c * pc.texelCount + t] = sum;
}
