#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "model_vertex.h"

// The decode path's vertex pass: hands the fragment pass its triangle's cache slots (flat) and each
// texture's weight at this corner. Interpolated across the triangle, a weight becomes the Gouraud-style
// blend of the corners' weights at the fragment (paper 5.1), so the fragment reads no per-triangle
// buffer: on lavapipe a storage-buffer read at a per-fragment offset is a loop over the lanes.
layout(std430, set = 0, binding = 2) readonly buffer Samples { TriangleSamples samples[]; };
// Shadows other objects cast on this one under the draw's light (decode.frag.glsl).
layout(std140, set = 0, binding = 5) uniform Shadow { BtfShadow shadow; };
#define BTFX_SHADOW_NO_ATLAS
#include "shadow.h"

layout(location = 0) out vec3 outBary; // the paper's (1 - s0 - s1, s0, s1)
layout(location = 1) flat out uvec4 outSlot[7];   // TriangleSamples.slot[e] at [e / 4][e % 4], its count at [6].w
layout(location = 8) out vec4 outWeight[7];       // weight of entry e at this corner at [e / 4][e % 4]
layout(location = 15) out vec3 outShadow;         // where the corner falls in the shadow map (shadow.h)

void main() {
  uint triangle = modelTriangle(), corner = modelCorner();
  uint count = samples[triangle].count;
  for (uint i = 0u; i < 7u; ++i) {
    outSlot[i] = uvec4(0u);
    outWeight[i] = vec4(0.0);
  }
  for (uint e = 0u; e < count; ++e) {
    outSlot[e / 4u][e % 4u] = samples[triangle].slot[e];
    outWeight[e / 4u][e % 4u] = samples[triangle].weight[e][corner];
  }
  outSlot[6].w = count;
  outBary = modelCornerBary();
  outShadow = shadowCoord(shadow.lookup, modelPosition());
  gl_Position = modelClipPosition();
}
