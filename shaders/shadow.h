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

// The fraction of the light that reaches the point at map coordinate `c` (shadowCoord): percentage-closer
// filtering, bilinear over the 2 x 2 map texels around the point (as a depth-compare sampler filters), a
// texel counting as occluded when a caster other than the receiver itself lies nearer the light by more
// than the bias; then the light left in shadow (params.y) as the floor. 1 past the map's far plane, so 1
// for a light without shadows (ShadowAtlas::none()).
// Without a branch: llvmpipe runs both sides of a branch, and the lanes' mask it then carries slows the
// rest of the shader. So the four texels are read wherever the point is: its block is clamped into the
// map, whose outer ring is empty (the map covers a sphere holding the whole scene, receivers included).
// Depths compare as 16-bit codes: a texel's packed word is below `reach` exactly when its depth code is
// below the point's; empty texels hold the farthest code (BTFX_SHADOW_EMPTY_TEXEL), so never occlude.
float shadowVisibility(ShadowLookup s, vec3 c) {
  int size = int(s.size);
  vec2 corner = floor(c.xy), f = c.xy - corner;
  ivec2 q = clamp(ivec2(corner), ivec2(0), ivec2(size - 2));
  int at = int(s.slot * s.size * s.size) + q.y * size + q.x;
  uint reach = uint(clamp(ceil(c.z * 65535.0), 0.0, 65535.0)) << 16;
  uvec4 t = uvec4(texelFetch(shadowTexels, at).x, texelFetch(shadowTexels, at + 1).x, texelFetch(shadowTexels, at + size).x,
                  texelFetch(shadowTexels, at + size + 1).x);
#ifdef BTFX_SHADOW_FROM_ALL // the receiver is no caster (CG meshes: BTFX_SELF_NONE)
  vec4 lit = vec4(greaterThanEqual(t, uvec4(reach)));
#else
  vec4 lit = 1.0 - vec4(lessThan(t, uvec4(reach))) * vec4(notEqual(t & 0xFFFFu, uvec4(s.self)));
#endif
  vec2 row = mix(lit.xz, lit.yw, f.x);
  return c.z + s.params.x > 1.0 ? 1.0 : mix(s.params.y, 1.0, mix(row.x, row.y, f.y));
}
#endif

#endif
