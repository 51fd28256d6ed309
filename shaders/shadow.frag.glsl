#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#define BTFX_SHADOW_NO_ATLAS
#include "shadow.h"

// Shadow casters: the nearest surface's light-clip depth and its caster id, packed in one texel
// (shadow.h's packShadowTexel; engine/render/shadow_map.h).
layout(push_constant) uniform Constants { ShadowConstants pc; };
layout(location = 0) out uint outDepthCaster;

void main() { outDepthCaster = packShadowTexel(gl_FragCoord.z, pc.casterId); }
