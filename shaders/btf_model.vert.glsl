#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// Draws a compressed model's mesh without an index buffer: vertex 3t + m is corner m of triangle t.
layout(std430, set = 0, binding = 0) readonly buffer Positions { float positions[]; }; // x, y, z per vertex
layout(std430, set = 0, binding = 1) readonly buffer Indices { uint indices[]; };     // 3 per triangle
layout(push_constant) uniform Constants { BtfModelConstants pc; };

layout(location = 0) flat out uint outTriangle;
layout(location = 1) out vec3 outBary; // the paper's (1 - s0 - s1, s0, s1)

void main() {
  uint triangle = uint(gl_VertexIndex) / 3u, corner = uint(gl_VertexIndex) % 3u;
  uint v = indices[triangle * 3u + corner];
  outTriangle = triangle;
  outBary = vec3(corner == 0u ? 1.0 : 0.0, corner == 1u ? 1.0 : 0.0, corner == 2u ? 1.0 : 0.0);
  gl_Position = pc.objectToClip * vec4(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u], 1.0);
}
