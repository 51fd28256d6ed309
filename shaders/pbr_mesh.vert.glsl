#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// Conventional meshes in a scene: vertices pulled from a storage buffer, world position and normal to
// the fragment pass.
layout(std430, set = 0, binding = 0) readonly buffer Vertices { MeshVertex vertices[]; };
layout(push_constant) uniform Constants { PbrMeshConstants pc; };

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;

void main() {
  MeshVertex v = vertices[gl_VertexIndex];
  outWorld = (pc.objectToWorld * v.position).xyz;
  outNormal = mat3(pc.objectToWorld) * v.normal.xyz; // uniform scale: no inverse transpose needed
  gl_Position = pc.objectToClip * v.position;
}
