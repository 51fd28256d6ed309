#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_16bit_storage : require
#extension GL_EXT_shader_explicit_arithmetic_types_int16 : require
#include "layout.h"

// Decodes requested textures of a compressed model straight from its stored numbers: int16 factors
// with per-vector float scales, alpha per term, int16 DC (compress/FORMATS.md). One invocation decodes
// one texel of one request, every channel.
layout(local_size_x = BTFX_DECODE_GROUP) in;

layout(std430, set = 0, binding = 0) readonly buffer Tensors { ModelTensor tensors[]; }; // [polygon * channels + c]
layout(std430, set = 0, binding = 1) readonly buffer Quantized { int16_t q[]; };
layout(std430, set = 0, binding = 2) readonly buffer Floats { float f[]; };
layout(std430, set = 0, binding = 3) readonly buffer Requests { DecodeRequest requests[]; };
layout(std430, set = 0, binding = 4) writeonly buffer Cache { float cache[]; }; // [slot][channel][texel]
layout(push_constant) uniform Constants { ModelDecodeConstants pc; };

const float kInvQuant = 1.0 / 32767.0;

void main() {
  uint t = gl_GlobalInvocationID.x;
  uint r = gl_GlobalInvocationID.y;
  if (t >= pc.texels || r >= pc.requests) return;
  DecodeRequest req = requests[r];
  uint lights = pc.lightTheta * pc.lightPhi;
  uint texture = req.view * lights + req.light;
  for (uint c = 0; c < pc.channels; ++c) {
    ModelTensor e = tensors[req.polygon * pc.channels + c];
    uint method = e.header.x, terms = e.header.y, qBase = e.header.z, fBase = e.header.w;
    float sum = 0.0;
    if (e.dc.x != BTFX_NO_DC) sum = uintBitsToFloat(e.dc.y) * float(q[e.dc.x + texture]) * kInvQuant;
    // Mode sizes and the index into each mode for this texel and texture.
    uint dim1 = method == 0u ? pc.views * lights : pc.views;
    uint idx1 = method == 0u ? texture : req.view;
    uint dim2 = method == 1u ? lights : pc.lightTheta;
    uint idx2 = method == 1u ? req.light : req.light / pc.lightPhi;
    uint idx3 = req.light % pc.lightPhi;
    uint base1 = qBase + terms * pc.texels;
    uint base2 = base1 + terms * dim1;
    uint base3 = base2 + terms * dim2;
    uint modes = method == 0u ? 2u : (method == 1u ? 3u : 4u);
    for (uint k = 0; k < terms; ++k) {
      float term = f[fBase + k]                                                       // alpha
                 * f[fBase + terms + k] * float(q[qBase + k * pc.texels + t])         // texel mode
                 * f[fBase + 2u * terms + k] * float(q[base1 + k * dim1 + idx1]);     // view or texture
      float scale = kInvQuant * kInvQuant;
      if (modes >= 3u) {
        term *= f[fBase + 3u * terms + k] * float(q[base2 + k * dim2 + idx2]);
        scale *= kInvQuant;
      }
      if (modes == 4u) {
        term *= f[fBase + 4u * terms + k] * float(q[base3 + k * pc.lightPhi + idx3]);
        scale *= kInvQuant;
      }
      sum += term * scale;
    }
    cache[(req.slot * pc.channels + c) * pc.texels + t] = sum;
  }
}
