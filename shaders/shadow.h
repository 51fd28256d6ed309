// GLSL: shadow-map lookups of a receiver (pbr_mesh, decode and factored: the vertex stage finds the
// map coordinate, the fragment stage filters the map there).
// Before including, define BTFX_SHADOW_ATLAS_BINDING: the binding of the atlas (engine/render/shadow_map.h);
// or BTFX_SHADOW_NO_ATLAS for the texel packing and shadowCoord alone (casters, vertex stages).
#ifndef BTFX_SHADERS_SHADOW_H
#define BTFX_SHADERS_SHADOW_H

#include "layout.h"

// One 32-bit texel per map texel: the light-clip depth as a 16-bit fraction (high half; the depth bias
// is two texels of a map, over 60 of these steps at 1024 texels) and the caster id (low half). Map after
// map in a uniform texel buffer, the atlas (a quarter of the bytes of an RGBA32F texel to draw and copy).
uint packShadowTexel(float depth, uint caster) {
  return (uint(clamp(depth, 0.0, 1.0) * 65535.0 + 0.5) << 16) | (caster & 0xFFFFu);
}

// Where `p` (in the lookup's receiver frame) falls in the light's map: x, y in map texels (texel
// centres at integers), z the light-clip depth less the bias. Affine in p (the maps are orthographic),
// so a vertex stage can compute it and the rasteriser interpolate it exactly.
vec3 shadowCoord(ShadowLookup s, vec3 p) {
  vec3 ndc = (s.toShadow * vec4(p, 1.0)).xyz;
  return vec3((ndc.xy * 0.5 + 0.5) * float(s.size) - 0.5, ndc.z - s.params.x);
}

#ifndef BTFX_SHADOW_NO_ATLAS
layout(set = 0, binding = BTFX_SHADOW_ATLAS_BINDING) uniform usamplerBuffer shadowTexels;

// The fraction of the light that reaches the point at map coordinate `c` (shadowCoord): 3 x 3
// percentage-closer filtering of the map's depths, a texel counting as occluded when a caster other than
// the receiver itself lies nearer the light by more than the bias; then the light left in shadow
// (params.y) as the floor. 1 where the light casts no shadow or the point lies outside its map.
float shadowVisibility(ShadowLookup s, vec3 c) {
  if (s.slot == BTFX_NO_SHADOW) return 1.0;
  float edge = float(s.size) - 0.5;
  if (c.x < -0.5 || c.x > edge || c.y < -0.5 || c.y > edge || c.z + s.params.x > 1.0) return 1.0;
  int size = int(s.size);
  ivec2 base = ivec2(floor(c.xy));
  uint first = s.slot * s.size * s.size;
  float lit = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = clamp(base + ivec2(dx, dy), ivec2(0), ivec2(size - 1));
      uint t = texelFetch(shadowTexels, int(first + uint(q.y * size + q.x))).x;
      uint caster = t & 0xFFFFu;
      bool occluded = float(t >> 16) * (1.0 / 65535.0) < c.z && caster != s.self && caster != 0u;
      lit += occluded ? 0.0 : 1.0;
    }
  return mix(s.params.y, 1.0, lit / 9.0);
}
#endif

#endif
