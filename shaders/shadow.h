// GLSL: shadow-map lookups of a receiver (pbr_mesh.frag.glsl, decode.frag.glsl, factored.frag.glsl).
// Before including, define BTFX_SHADOW_ATLAS_BINDING: the binding of the atlas (engine/render/shadow_map.h).
#ifndef BTFX_SHADERS_SHADOW_H
#define BTFX_SHADERS_SHADOW_H

#include "layout.h"

// (depth, caster id, -, -) per texel, map after map: a uniform texel buffer (one gather per fetch on lavapipe).
layout(set = 0, binding = BTFX_SHADOW_ATLAS_BINDING) uniform samplerBuffer shadowTexels;

// The fraction of the light that reaches `p` (in the lookup's receiver frame): 3 x 3 percentage-closer
// filtering of the map's depths, a texel counting as occluded when a caster other than the receiver
// itself lies nearer the light by more than the bias; then the light left in shadow (params.y) as the
// floor. 1 where the light casts no shadow or p lies outside its map.
float shadowVisibility(ShadowLookup s, vec3 p) {
  if (s.slot == BTFX_NO_SHADOW) return 1.0;
  vec4 clip = s.toShadow * vec4(p, 1.0);
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (uv.x < 0.0 || uv.x > 1.0 || uv.y < 0.0 || uv.y > 1.0 || ndc.z > 1.0) return 1.0;
  int size = int(s.size);
  ivec2 base = ivec2(floor(uv * float(size) - 0.5));
  uint first = s.slot * s.size * s.size;
  float lit = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = clamp(base + ivec2(dx, dy), ivec2(0), ivec2(size - 1));
      vec2 t = texelFetch(shadowTexels, int(first + uint(q.y * size + q.x))).xy;
      bool occluded = t.x < ndc.z - s.params.x && uint(t.y) != s.self && t.y > 0.5;
      lit += occluded ? 0.0 : 1.0;
    }
  return mix(s.params.y, 1.0, lit / 9.0);
}

#endif
