#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// Shadow casters, captured objects: corners pulled as model_vertex.h pulls them (no index buffer bound).
layout(std430, set = 0, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, set = 0, binding = 1) readonly buffer Indices { uint indices[]; };
layout(push_constant) uniform Constants { ShadowConstants pc; };

void main() {
  uint v = indices[uint(gl_VertexIndex)];
  gl_Position = pc.objectToLightClip * vec4(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u], 1.0);
}
