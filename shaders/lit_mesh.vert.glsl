#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

layout(std430, set = 0, binding = 0) readonly buffer Vertices { MeshVertex vertices[]; };
layout(push_constant) uniform Constants { LitMeshConstants pc; };

layout(location = 0) out vec3 outNormal;

void main() {
  MeshVertex v = vertices[gl_VertexIndex];
  outNormal = v.normal.xyz;
  gl_Position = pc.viewProjection * vec4(v.position.xyz, 1.0);
}
