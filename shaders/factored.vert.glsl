#version 450
#extension GL_GOOGLE_include_directive : require
#include "model_vertex.h"

// The factored path's vertex pass: the triangle index and the corner's barycentrics for the fragment.
layout(location = 0) flat out uint outTriangle;
layout(location = 1) out vec3 outBary; // the paper's (1 - s0 - s1, s0, s1)
layout(location = 2) out vec3 outObject; // object-frame position, for the shadow lookup

void main() {
  outTriangle = modelTriangle();
  outBary = modelCornerBary();
  outObject = modelPosition();
  gl_Position = modelClipPosition();
}
