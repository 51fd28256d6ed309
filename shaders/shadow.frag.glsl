#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// Shadow casters: the nearest surface's light-clip depth and its caster id (engine/render/shadow_map.h).
layout(push_constant) uniform Constants { ShadowConstants pc; };
layout(location = 0) out vec4 outDepthCaster;

void main() { outDepthCaster = vec4(gl_FragCoord.z, float(pc.casterId), 0.0, 0.0); }
