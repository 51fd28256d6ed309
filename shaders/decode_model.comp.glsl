#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_vote : require
#include "layout.h"
#include "model_terms.h"
#include "texel_lattice.h"

// Decodes requested textures of a compressed model straight from its stored numbers: int16 factors
// with per-vector float scales, alpha per term, int16 DC (format/FORMATS.md). One invocation decodes
// four texels of one request, every cached channel, into four RGBA texels of the cache (layout.h): a
// term's four texel values come in one 8-byte load (texel rows are padded to BTFX_TEXEL_ROW_ALIGN), and
// a texture takes 5 subgroups of lavapipe's 8 lanes where one texel a lane took 17. The lanes of a
// subgroup share their request, so a term's condition factor (alpha times its view and light values,
// with the texel vector's scale) is computed once per subgroup, one lane per term, and shuffled to the
// others (no workgroup barrier: lavapipe's barriers cost more than the loads they save). Channels are
// decoded by separate calls, not a loop, so that no vector is indexed by a variable (llvmpipe runs such
// indexing lane by lane).
layout(local_size_x = BTFX_DECODE_GROUP) in;

layout(std430, set = 0, binding = 0) readonly buffer Tensors { ModelTensor tensors[]; }; // [polygon * channels + c]
layout(std430, set = 0, binding = 2) readonly buffer Requests { DecodeRequest requests[]; };
layout(set = 0, binding = 3, rgba32f) writeonly uniform imageBuffer cache; // texel slot * texels + t
layout(push_constant) uniform Constants { ModelDecodeConstants pc; };

// The model's int16 array read four values at a time.
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer Int16x4Array { i16vec4 v[]; };

// Channel tensor c of the request's polygon at this lane's four texels (texel false: a lane past the
// texture's end, which only helps with the shuffles).
vec4 decodeChannel(uint c, DecodeRequest req, uint lane, bool texel) {
  Int16Array q = modelNumbers(pc.factorsLo, pc.factorsHi);
  Int16x4Array q4 = Int16x4Array(uvec2(pc.factorsLo, pc.factorsHi));
  ModelTensor e = tensors[req.polygon * pc.channels + c];
  TermModes m = termModes(e, pc.texels, pc.views, pc.lightTheta, pc.lightPhi, req.view, req.light);
  vec4 sum = vec4(textureDc(q, e, req.view * pc.lightTheta * pc.lightPhi + req.light));
  uint row = e.factorOffset / 4u + lane, rowStride = texelRowStride(pc.texels) / 4u; // in i16vec4s
  for (uint k0 = 0; k0 < m.terms; k0 += gl_SubgroupSize) {
    uint n = min(m.terms - k0, gl_SubgroupSize);
    uint k = k0 + gl_SubgroupInvocationID;
    float factor = k < m.terms ? conditionFactor(q, m, k) * texelFactorScale(e, k) * kInvQuant : 0.0;
    for (uint j = 0; j < n; ++j) {
      float w = subgroupShuffle(factor, j);
      if (texel) sum += w * vec4(q4.v[row + (k0 + j) * rowStride]);
    }
  }
  return sum;
}

void main() {
  uint lane = gl_GlobalInvocationID.x; // texels 4 lane .. 4 lane + 3
  uint r = gl_WorkGroupID.y;
  if (r >= pc.requests) return; // the whole workgroup: every lane of a subgroup stays for the shuffles
  uint t0 = 4u * lane;
  bool texel = t0 < pc.texels;
  if (subgroupAll(!texel)) return;
  DecodeRequest req = requests[r];
  uint colours = min(pc.colourChannels, BTFX_CACHE_COLOURS);
  vec4 red = colours > 0u ? decodeChannel(0u, req, lane, texel) : vec4(0.0);
  vec4 green = colours > 1u ? decodeChannel(1u, req, lane, texel) : vec4(0.0);
  vec4 blue = colours > 2u ? decodeChannel(2u, req, lane, texel) : vec4(0.0);
  vec4 alpha = pc.channels > pc.colourChannels ? decodeChannel(pc.colourChannels, req, lane, texel) : vec4(1.0);
  if (!texel) return;
  for (uint i = 0; i < 4u; ++i) {
    if (t0 + i >= pc.texels) break;
    vec4 v = vec4(red[i], green[i], blue[i], alpha[i]);
    if (pc.colourSpace == BTFX_COLOUR_LUM_CHROMA) v.rgb = lumChromaToRgb(v.rgb);
    imageStore(cache, int(req.slot * pc.texels + t0 + i), v);
  }
}
