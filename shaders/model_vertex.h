// GLSL: where the vertex passes of a compressed model (decode.vert.glsl, factored.vert.glsl) find a
// corner: the mesh is drawn without an index buffer, vertex 3t + m being corner m of triangle t. Declares
// the mesh's bindings 0 and 1 of set 0 and, through draw_constants.h, the push constants.
#ifndef BTFX_SHADERS_MODEL_VERTEX_H
#define BTFX_SHADERS_MODEL_VERTEX_H

#include "draw_constants.h"

layout(std430, set = 0, binding = 0) readonly buffer Positions { float positions[]; }; // x, y, z per vertex
layout(std430, set = 0, binding = 1) readonly buffer Indices { uint indices[]; };     // 3 per triangle

uint modelTriangle() { return uint(gl_VertexIndex) / 3u; }
uint modelCorner() { return uint(gl_VertexIndex) % 3u; }

// The paper's (1 - s0 - s1, s0, s1) at this corner.
vec3 modelCornerBary() {
  uint corner = modelCorner();
  return vec3(corner == 0u ? 1.0 : 0.0, corner == 1u ? 1.0 : 0.0, corner == 2u ? 1.0 : 0.0);
}

// The corner's position in the object frame.
vec3 modelPosition() {
  uint v = indices[modelTriangle() * 3u + modelCorner()];
  return vec3(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u]);
}

vec4 modelClipPosition() { return pc.objectToClip * vec4(modelPosition(), 1.0); }

#endif
