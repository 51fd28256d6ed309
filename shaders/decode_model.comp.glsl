#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_vote : require
#include "layout.h"
#include "model_terms.h"
#include "texel_lattice.h"

// Decodes requested textures of a compressed model straight from its stored numbers: int16 factors
// with per-vector float scales, alpha per term, int16 DC (format/FORMATS.md). One invocation decodes
// one texel of one request, every cached channel, into one RGBA texel of the cache (layout.h). The
// lanes of a subgroup share their request, so a term's condition factor (alpha times its view and light
// values) is computed once per subgroup, by one lane, and shuffled to the others (no workgroup barrier:
// lavapipe's barriers cost more than the loads they save).
layout(local_size_x = BTFX_DECODE_GROUP) in;

layout(std430, set = 0, binding = 0) readonly buffer Tensors { ModelTensor tensors[]; }; // [polygon * channels + c]
layout(std430, set = 0, binding = 2) readonly buffer Requests { DecodeRequest requests[]; };
layout(set = 0, binding = 3, rgba32f) writeonly uniform imageBuffer cache; // texel slot * texels + t
layout(push_constant) uniform Constants { ModelDecodeConstants pc; };

void main() {
  uint t = gl_GlobalInvocationID.x;
  uint r = gl_WorkGroupID.y;
  if (r >= pc.requests) return; // the whole workgroup: every lane of a subgroup stays for the shuffles
  bool texel = t < pc.texels;    // the last group of a request has lanes past its texels
  if (subgroupAll(!texel)) return;
  Int16Array q = modelNumbers(pc.factorsLo, pc.factorsHi);
  DecodeRequest req = requests[r];
  uint texture = req.view * pc.lightTheta * pc.lightPhi + req.light;
  vec4 value = vec4(0.0, 0.0, 0.0, 1.0);
  for (uint c = 0; c < pc.channels; ++c) {
    bool alpha = c >= pc.colourChannels;
    if (!alpha && c >= BTFX_CACHE_COLOURS) continue;
    ModelTensor e = tensors[req.polygon * pc.channels + c];
    TermModes m = termModes(e, pc.texels, pc.views, pc.lightTheta, pc.lightPhi, req.view, req.light);
    float sum = textureDc(q, e, texture);
    for (uint k0 = 0; k0 < m.terms; k0 += gl_SubgroupSize) {
      uint n = min(m.terms - k0, gl_SubgroupSize);
      uint k = k0 + gl_SubgroupInvocationID;
      float condition = k < m.terms ? conditionFactor(q, m, k) : 0.0;
      float texelScale = k < m.terms ? texelFactorScale(e, k) : 0.0;
      for (uint j = 0; j < n; ++j) {
        float factor = subgroupShuffle(condition, j), scale = subgroupShuffle(texelScale, j);
        if (texel) sum += scale * float(q.v[e.factorOffset + (k0 + j) * pc.texels + t]) * kInvQuant * factor;
      }
    }
    value[alpha ? 3u : c] = sum;
  }
  if (!texel) return;
  if (pc.colourSpace == BTFX_COLOUR_LUM_CHROMA) value.rgb = lumChromaToRgb(value.rgb);
  imageStore(cache, int(req.slot * pc.texels + t), value);
}
