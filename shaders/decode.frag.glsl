#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "draw_constants.h"
#include "texel_lattice.h"

// The decode path's fragment pass, the paper's texture synthesis (5.1): at each of the triangle's
// corners, the nine-sample blend of decoded textures; across the triangle, the Gouraud-style blend of
// the three with the texture coordinates (0,0), (1,0), (0,1) at corners 0, 1, 2; texels looked up on
// the triangle's lattice with linear interpolation between lattice points. With alpha (paper 5.2), each
// sample's weight is multiplied by its alpha at the texel and the colour divided by the sum of the
// modulated weights, so background captured at the contour never bleeds in; the fragment's alpha is the
// modulated weights' share, blended over what the frame holds.
layout(set = 0, binding = 3) uniform samplerBuffer cache; // RGBA texel slot * texels + t (layout.h)
#define BTFX_SHADOW_ATLAS_BINDING 4
#include "shadow.h"
// Shadows other objects cast on this one under the draw's light (the captured textures hold its own).
layout(std140, set = 0, binding = 5) uniform Shadow { BtfShadow shadow; };

layout(location = 0) in vec3 inBary;
layout(location = 1) flat in uvec4 inSlot[7];  // the triangle's distinct cache slots (decode.vert.glsl)
layout(location = 8) in vec4 inWeight[7];      // their weights, blended across the triangle
layout(location = 15) in vec3 inShadow; // the shadow-map coordinate (decode.vert.glsl)
layout(location = 0) out vec4 outColor;

// Texture `slot` at the lattice point: three texel fetches, each one RGBA texel.
vec4 cachedTexel(uint slot, LatticePoint p) {
  int base = int(slot * pc.texels);
  return p.weight.x * texelFetch(cache, base + int(p.texel.x)) + p.weight.y * texelFetch(cache, base + int(p.texel.y)) +
         p.weight.z * texelFetch(cache, base + int(p.texel.z));
}

void main() {
  LatticePoint p = latticePoint(inBary.yz, pc.side);
  bool useAlpha = pc.alphaChannel != BTFX_NO_ALPHA;
  vec3 color = vec3(0.0);
  float total = 0.0, covered = 0.0;
  uint count = inSlot[6].w;
  for (uint e = 0u; e < BTFX_TRIANGLE_SAMPLES; ++e) {
    if (e >= count) break;
    float weight = inWeight[e / 4u][e % 4u];
    if (weight == 0.0) continue;
    vec4 texel = cachedTexel(inSlot[e / 4u][e % 4u], p);
    total += weight;
    if (useAlpha) {
      weight *= clamp(texel.a, 0.0, 1.0);
      covered += weight;
    }
    color += weight * texel.rgb;
  }
  if (pc.channels == 1u) color = vec3(color.r);
  if (!useAlpha) {
    outColor = codesToLinear(color);
  } else {
    outColor = codesToLinear(covered > 0.0 ? color / covered : vec3(0.0));
    outColor.a = total > 0.0 ? covered / total : 0.0;
  }
  outColor.rgb *= pc.tint.rgb * shadowVisibility(shadow.lookup, inShadow);
}
