#version 450
#extension GL_GOOGLE_include_directive : require
#include "model_vertex.h"
// Shadows other objects cast on this one under the draw's light (factored.frag.glsl).
layout(std140, set = 0, binding = 5) uniform Shadow { BtfShadow shadow; };
#define BTFX_SHADOW_NO_ATLAS
#include "shadow.h"

// The factored path's vertex pass: the triangle index and the corner's barycentrics for the fragment.
layout(location = 0) flat out uint outTriangle;
layout(location = 1) out vec3 outBary; // the paper's (1 - s0 - s1, s0, s1)
layout(location = 2) out vec3 outShadow; // where the corner falls in the shadow map (shadow.h)

void main() {
  outTriangle = modelTriangle();
  outBary = modelCornerBary();
  outShadow = shadowCoord(shadow.lookup, modelPosition());
  gl_Position = modelClipPosition();
}
