#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// Conventional meshes in a scene: vertices pulled from a storage buffer, world position and normal to
// the fragment pass, and where the vertex falls in the first lights' shadow maps (shadow.h's shadowCoord, a
// little off the surface along the normal on the light's side, so that it does not shadow itself): affine
// in the position, so interpolated exactly, and a fragment does not transform it. Built twice
// (shaders/CMakeLists.txt): with BTFX_TEXTURED (pbr_mesh_textured.vert) it hands on the texture
// coordinates too, which an untextured mesh does not pay for.
layout(std430, set = 0, binding = 0) readonly buffer Vertices { MeshVertex vertices[]; };
layout(push_constant) uniform Constants { PbrMeshConstants pc; };
layout(std140, set = 0, binding = 1) uniform Shading { PbrShading shading; };
#define BTFX_SHADOW_NO_ATLAS
#include "shadow.h"

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec3 outShadow[BTFX_MESH_SHADOW_VARYINGS];
#ifdef BTFX_TEXTURED
layout(location = 2 + BTFX_MESH_SHADOW_VARYINGS) out vec2 outTexcoord;
#endif

void main() {
  MeshVertex v = vertices[gl_VertexIndex];
  const vec4 position = vec4(v.position.xyz, 1.0);
  outWorld = (pc.objectToWorld * position).xyz;
  outNormal = mat3(pc.objectToWorld) * v.normal.xyz; // uniform scale: no inverse transpose needed
  vec3 n = normalize(outNormal);
  for (uint i = 0u; i < BTFX_MESH_SHADOW_VARYINGS; ++i) {
    if (i >= shading.lightCount) break;
    ShadowLookup s = shading.lights[i].shadow;
    vec3 towardLight = dot(n, shading.lights[i].direction.xyz) < 0.0 ? -n : n;
    outShadow[i] = shadowCoord(s, outWorld + s.params.z * towardLight);
  }
#ifdef BTFX_TEXTURED
  outTexcoord = vec2(v.position.w, v.normal.w);
#endif
  gl_Position = pc.objectToClip * position;
}
