#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

layout(push_constant) uniform Constants { LitMeshConstants pc; };

layout(location = 0) in vec3 inNormal;
layout(location = 0) out vec4 outColor;

void main() {
  // Lambert plus a constant ambient term, in linear RGB; the readback encodes sRGB for PNG.
  vec3 n = normalize(inNormal);
  float diffuse = max(dot(n, pc.lightDirection.xyz), 0.0);
  float ambient = pc.albedo.a;
  outColor = vec4(pc.albedo.rgb * (ambient + (1.0 - ambient) * diffuse), 1.0);
}
