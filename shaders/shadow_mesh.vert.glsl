#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// Shadow casters, conventional meshes: vertices pulled as pbr_mesh.vert.glsl pulls them (index buffer bound).
layout(std430, set = 0, binding = 0) readonly buffer Vertices { MeshVertex vertices[]; };
layout(push_constant) uniform Constants { ShadowConstants pc; };

void main() { gl_Position = pc.objectToLightClip * vec4(vertices[gl_VertexIndex].position.xyz, 1.0); }
