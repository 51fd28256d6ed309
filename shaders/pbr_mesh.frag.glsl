#version 450
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

// A simple physically based material under the scene's directional lights: Lambert diffuse plus a GGX
// specular lobe (Smith height-correlated visibility, Schlick Fresnel, F0 = 0.04 or the base colour for
// metals), the usual metallic-roughness model; plus ambient x base colour. Lights are scaled so that a
// Lambert surface of albedo a facing a light of radiance E shows a E, as the captured objects' textures
// show the rig lamp's light. Linear RGB out; the readback encodes sRGB for PNG. Built twice
// (shaders/CMakeLists.txt): with BTFX_TEXTURED (pbr_mesh_textured.frag) the base colour is the
// material's times its texture's (an sRGB image, sampled trilinearly, repeating).
// A uniform buffer: on lavapipe its reads are constant loads, where a storage buffer's are per lane.
layout(std140, set = 0, binding = 1) uniform Shading { PbrShading shading; };
#define BTFX_SHADOW_ATLAS_BINDING 2
#define BTFX_SHADOW_FROM_ALL // meshes receive every shadow, their own included: no caster test
#include "shadow.h"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inShadow[BTFX_MESH_SHADOW_VARYINGS]; // the first lights' map coordinates (pbr_mesh.vert.glsl)
#ifdef BTFX_TEXTURED
layout(location = 2 + BTFX_MESH_SHADOW_VARYINGS) in vec2 inTexcoord;
layout(set = 0, binding = 3) uniform sampler2D baseColorTexture;
#endif
layout(location = 0) out vec4 outColor;

// The lights a pipeline is made for (engine/render/pbr_mesh_pass.h): a constant loop bound, so that
// llvmpipe unrolls the loop and indexes the lights with constants (a loop bounded by the uniform costs
// about as much as the shading). The loop has no branch (llvmpipe runs both sides of one under a lanes'
// mask, which slows the rest): the pass fills the lights it was made for past lightCount with black ones
// without shadows, and a light behind the surface adds nothing through max(n.l, 0).
layout(constant_id = 0) const uint kLights = BTFX_MAX_LIGHTS;

void main() {
  vec3 n = normalize(inNormal);
  vec3 v = normalize(shading.cameraPosition.xyz - inWorld);
  if (dot(n, v) < 0.0) n = -n; // two-sided: planes and open meshes are lit on the side seen
#ifdef BTFX_TEXTURED
  vec3 texel = texture(baseColorTexture, inTexcoord).rgb; // the parts of the material that scale with the base colour
#else
  const vec3 texel = vec3(1.0);
#endif
  vec3 diffuse = shading.diffuse.rgb * texel, f0 = shading.f0.rgb * texel + shading.f0.a;
  float a2 = shading.diffuse.a;
  vec3 color = shading.ambient.rgb * texel;
  float nv = max(dot(n, v), 1e-4);
  for (uint i = 0u; i < kLights; ++i) {
    vec3 l = shading.lights[i].direction.xyz;
    float cosine = dot(n, l), nl = max(cosine, 1e-4);
    // Where the point falls in the light's map, a little off the surface along its normal, so that it
    // does not shadow itself (acne): from the vertex stage for the first lights.
    ShadowLookup s = shading.lights[i].shadow;
    vec3 c = i < BTFX_MESH_SHADOW_VARYINGS ? inShadow[min(i, BTFX_MESH_SHADOW_VARYINGS - 1u)] : shadowCoord(s, inWorld + s.params.z * n);
    float visible = shadowVisibility(s, c);
    vec3 h = normalize(l + v);
    float nh = max(dot(n, h), 0.0), vh = max(dot(v, h), 0.0);
    float q = nh * nh * (a2 - 1.0) + 1.0;
    float dPi = a2 / (q * q); // PI x the GGX distribution
    float visibility = 0.5 / (nl * sqrt(nv * nv * (1.0 - a2) + a2) + nv * sqrt(nl * nl * (1.0 - a2) + a2));
    float m = 1.0 - vh, m2 = m * m;
    vec3 fresnel = f0 + (1.0 - f0) * (m2 * m2 * m);
    // (diffuse / PI + specular) x E x cos, times PI so that albedo a under E shows a E.
    color += ((1.0 - fresnel) * diffuse + (dPi * visibility) * fresnel) * shading.lights[i].radiance.rgb * (max(cosine, 0.0) * visible);
  }
  outColor = vec4(color, 1.0);
}
