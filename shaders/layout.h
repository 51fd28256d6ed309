// Storage-buffer and push-constant layouts shared by GLSL and C++. Included by shaders (GLSL 4.50 with
// GL_EXT_scalar_block_layout not required: every member is a 4-byte scalar, vec4, uvec4 or mat4) and by
// engine/ C++, where the static_asserts below pin sizes and offsets to what std430 gives.
// Rules: never vec3 (std430 aligns it to 16, glm::vec3 is 12); pad structs to 16 bytes.
#ifndef BTFX_SHADERS_LAYOUT_H
#define BTFX_SHADERS_LAYOUT_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace btfx::gpu {
using uint = uint32_t;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#define BTFX_STRUCT(name) struct name
#else
#define BTFX_STRUCT(name) struct name
#endif

// Workgroup size of decode_terms.comp.glsl; lavapipe's subgroup is 8 lanes, so a multiple of 8.
#define BTFX_DECODE_GROUP 64

// One vertex of a mesh drawn by vertex pulling: position.w = 1, normal.w = 0.
BTFX_STRUCT(MeshVertex) {
  vec4 position;
  vec4 normal;
};

// Push constants of lit_mesh.*.glsl (128 bytes is lavapipe's and the spec's minimum limit).
BTFX_STRUCT(LitMeshConstants) {
  mat4 viewProjection; // world to clip, Vulkan clip space (y down, depth 0..1)
  vec4 lightDirection; // unit vector toward the light, world frame; w unused
  vec4 albedo;         // linear RGB; a = ambient fraction
};

// Push constants of decode_terms.comp.glsl: out[c][t] = dc[c] + sum_k coefficients[c][k] * basis[k][t].
BTFX_STRUCT(DecodeConstants) {
  uint texelCount;
  uint termCount;
  uint conditionCount;
  uint pad0;
};

// One channel tensor of a compressed model, as decode_model.comp.glsl finds its arrays (engine/gpu_model.h).
// A polygon has `stride` tensors: its colour channels, then its alpha when the model has alpha.
// Offsets count elements of the model's int16 array (factors, DC) or float array (alpha, scales).
BTFX_STRUCT(ModelTensor) {
  uvec4 header; // method (0 svd, 1 tpe3, 2 tpe4), terms K, factor offset (int16), scale offset (float)
  uvec4 dc;     // DC offset (int16; BTFX_NO_DC when absent), DC scale as float bits,
                // offset of the tensor's 3 (K + 1) floats in the factored path's coefficient buffer,
                // a constant added to every value as float bits (1.0 for the alpha of an opaque polygon, else 0)
};
#define BTFX_NO_DC 0xffffffffu

// A texture to decode: polygon, view sample v = i_vtheta * N_vphi + i_vphi, light sample
// l = i_ltheta * N_lphi + i_lphi, and the cache slot it goes to.
BTFX_STRUCT(DecodeRequest) {
  uint polygon;
  uint view;
  uint light;
  uint slot;
};

// Push constants of decode_model.comp.glsl.
BTFX_STRUCT(ModelDecodeConstants) {
  uint texels;
  uint channels; // tensors per polygon (the stride), all decoded into each slot
  uint views;      // N_vtheta * N_vphi
  uint lightTheta; // N_ltheta
  uint lightPhi;   // N_lphi
  uint requests;
  uint factorsLo; // device address of the model's int16 array (engine/gpu_model.h), low and high words
  uint factorsHi;
  uint colourChannels; // colour tensors per polygon; an alpha tensor follows them when channels exceeds this
  uint colourSpace;    // BTFX_COLOUR_RGB, or BTFX_COLOUR_LUM_CHROMA: turned back to RGB as decoded
};
// What a model's three colour channels hold (compress/colour_space.h).
#define BTFX_COLOUR_RGB 0u
#define BTFX_COLOUR_LUM_CHROMA 1u

// The decode path's texture cache (engine/texel_buffer.h): slot s, texel t is RGBA32F texel s * texels + t,
// the first three colour channels in xyz (a grey model's in x) and alpha in w (1 where a texture has none),
// in camera codes; a fourth colour channel is not drawn and not cached.
#define BTFX_CACHE_COLOURS 3u

// The distinct textures one triangle's corners blend, for btf_model.frag.glsl: entry e holds a cache slot
// and that texture's weight at each of the three corners (0 where the corner does not use it; the
// fragment weights them with its barycentrics). Corners that share conditions (no deformation) share
// their nine textures, so a fragment reads 9 textures instead of 27.
#define BTFX_TRIANGLE_SAMPLES 27
BTFX_STRUCT(TriangleSamples) {
  uvec4 slot[7];    // slot[e / 4][e % 4] for e < count; slot[6].w = count (<= 27)
  vec4 weight[27];  // xyz: weight at corners 0, 1, 2; w unused
};

// The factored path's input for one triangle (factor_coefficients.comp.glsl): entry corner * 9 + n holds
// the texture (view sample * lights + light sample) and weight of sample n at the corner.
BTFX_STRUCT(TriangleConditions) {
  uvec4 texture[7]; // 28 entries, the last unused
  vec4 weight[7];
};

// Push constants of factor_coefficients.comp.glsl. It writes, per channel tensor, the coefficient of
// term k at corner m, coefficients[offset + 3 k + m], with every factor but the texel mode's int16
// values folded in, and the blended DC at [offset + 3 K + m]: a fragment then sums K terms.
BTFX_STRUCT(FactorConstants) {
  uint texels;
  uint channels;   // tensors per polygon (the stride)
  uint views;      // N_vtheta * N_vphi
  uint lightTheta; // N_ltheta
  uint lightPhi;   // N_lphi
  uint polygons;
  uint factorsLo; // device address of the model's int16 array, low and high words
  uint factorsHi;
};

// Push constants of btf_model.*.glsl and btf_factored.frag.glsl.
#define BTFX_NO_ALPHA 0xffffffffu
BTFX_STRUCT(BtfModelConstants) {
  mat4 objectToClip; // object (turntable) frame to Vulkan clip space
  uint texels;       // Nt = n (n + 1) / 2
  uint side;         // n, texels along an edge of the triangle lattice
  uint channels;     // colour channels (1 or 3)
  uint stride;       // channels per cache slot and tensors per polygon: colour, then alpha if the model has it
  uint alphaChannel; // where alpha is, or BTFX_NO_ALPHA to draw opaque (paper 5.2 blending off)
  uint factorsLo;    // factored path: device address of the model's int16 array, low and high words
  uint factorsHi;
  uint colourSpace;  // factored path: BTFX_COLOUR_RGB or BTFX_COLOUR_LUM_CHROMA (the decode path's cache is RGB)
};

#ifdef __cplusplus
static_assert(sizeof(TriangleSamples) == 544);
static_assert(sizeof(TriangleConditions) == 224);
static_assert(sizeof(FactorConstants) == 32);
static_assert(sizeof(BtfModelConstants) == 96 && offsetof(BtfModelConstants, alphaChannel) == 80);
static_assert(sizeof(ModelTensor) == 32 && offsetof(ModelTensor, dc) == 16);
static_assert(sizeof(DecodeRequest) == 16);
static_assert(sizeof(ModelDecodeConstants) == 40);
static_assert(sizeof(MeshVertex) == 32 && offsetof(MeshVertex, normal) == 16);
static_assert(sizeof(LitMeshConstants) == 96 && offsetof(LitMeshConstants, lightDirection) == 64 &&
              offsetof(LitMeshConstants, albedo) == 80);
static_assert(sizeof(LitMeshConstants) <= 128, "push constants beyond the guaranteed 128 bytes");
static_assert(sizeof(DecodeConstants) == 16);
} // namespace btfx::gpu
#endif

#endif
