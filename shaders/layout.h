// Storage-buffer and push-constant layouts shared by GLSL and C++. Included by shaders (GLSL 4.50 with
// GL_EXT_scalar_block_layout not required: every member is a 4-byte scalar, an array of them, a vec4, a
// uvec4 or a mat4) and by engine/ C++, where the static_asserts below pin sizes and offsets to what std430
// gives. Rules: never vec3 (std430 aligns it to 16, glm::vec3 is 12); pad structs held in arrays to 16 bytes.
#ifndef BTFX_SHADERS_LAYOUT_H
#define BTFX_SHADERS_LAYOUT_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace btfx::gpu {
using uint = uint32_t;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#endif

// Workgroup size of the compute shaders (decode_terms, decode_model, factored_coefficients); lavapipe's
// subgroup is 8 lanes, so a multiple of 8.
#define BTFX_DECODE_GROUP 64

// The texel mode of a compressed model's tensor on the GPU (engine/render/gpu_model.h) starts on a
// multiple of 4 int16 values and stores each term's row of Nt values padded to a multiple of 4, so that
// decode_model.comp.glsl reads four texels with one 8-byte load.
#define BTFX_TEXEL_ROW_ALIGN 4

// One vertex of a mesh drawn by vertex pulling (engine::meshVertices): texture coordinates in the w's.
struct MeshVertex {
  vec4 position; // xyz; w: texture u
  vec4 normal;   // xyz; w: texture v
};

// Push constants of lit_mesh.*.glsl (128 bytes is lavapipe's and the spec's minimum limit).
struct LitMeshConstants {
  mat4 viewProjection; // world to clip, Vulkan clip space (y down, depth 0..1)
  vec4 lightDirection; // unit vector toward the light, world frame; w unused
  vec4 albedo;         // linear RGB; a = ambient fraction
};

// Conventional meshes in a scene (pbr_mesh.*.glsl): push constants, then a uniform buffer per draw with
// the material and the frame's lights (std140 gives these structs the offsets std430 gives: every
// member is a vec4, a mat4 or four uints, and PbrLight is a multiple of 16 bytes).
#define BTFX_MAX_LIGHTS 8
// Lights whose shadow-map coordinates a mesh's vertex stage hands on (pbr_mesh.vert.glsl); on lavapipe
// every declared varying is interpolated, used or not, so the rest are found per fragment.
#define BTFX_MESH_SHADOW_VARYINGS 2
struct PbrMeshConstants {
  mat4 objectToClip;  // object to Vulkan clip space
  mat4 objectToWorld; // rotation, uniform scale and translation: normals use its upper 3x3
};
// Shadow maps (engine/render/shadow_map.h): each shadowed light's map is a square of packed (depth,
// caster id) texels in one texel buffer, the atlas; casters draw it through shadow.frag.glsl,
// receivers read it through shadow.h.
#define BTFX_NO_SHADOW 0xFFFFFFFFu // a light's map slot where it casts no shadow (its lookups: ShadowAtlas::none())
#define BTFX_SELF_NONE 0xFFFFFFFFu // ShadowLookup.self: every caster shadows this receiver (CG meshes)
#define BTFX_SHADOW_EMPTY_TEXEL 0xFFFF0000u // a map texel where nothing was drawn: the farthest depth, caster id 0
#define BTFX_NO_SHADOW_SIZE 2u // ShadowLookup.size of a light without shadows: the filter reads the atlas's first 2 x 2 texels
struct ShadowConstants {
  mat4 objectToLightClip;
  uint casterId; // 1, 2, ... (16 bits); 0 where nothing was drawn
  uint pad0, pad1, pad2;
};
struct ShadowLookup {
  mat4 toShadow; // the receiver's frame (object frame for captured objects, world for meshes) to the light's clip space
  uint slot;     // which map of the atlas
  uint size;     // texels along a side of a map
  uint self;     // the receiver's own caster id, whose shadows it ignores (captured textures hold their own), or BTFX_SELF_NONE
  uint pad0;
  vec4 params;   // x: depth bias (light clip units), y: light left in shadow (0..1), z: normal offset (world units)
};

struct PbrLight {
  vec4 direction; // unit, toward the light, world frame
  vec4 radiance;  // rgb: colour x intensity (a Lambert surface of albedo 1 facing it shows rgb)
  ShadowLookup shadow;
};
// The material comes worked out per draw (PbrMeshPass::draw), the parts that scale with the base colour
// apart from those that do not, so that a fragment does no arithmetic on uniforms alone.
struct PbrShading {
  vec4 diffuse;        // rgb: (1 - metallic) x base colour (linear); a: alpha^2 of GGX (alpha = roughness^2)
  vec4 f0;             // Fresnel at normal incidence, rgb + a: rgb metallic x base colour, a 0.04 (1 - metallic)
  vec4 cameraPosition; // world frame; w unused
  vec4 ambient;        // rgb: the ambient light x base colour
  uint lightCount;
  uint pad0, pad1, pad2;
  PbrLight lights[BTFX_MAX_LIGHTS];
};

// Per draw of a captured object (decode.frag.glsl, factored.frag.glsl): its light's shadow map.
struct BtfShadow {
  ShadowLookup lookup;
};

// Push constants of decode_terms.comp.glsl: out[c][t] = dc[c] + sum_k coefficients[c][k] * basis[k][t].
struct DecodeConstants {
  uint texelCount;
  uint termCount;
  uint conditionCount;
  uint pad0;
};

// How a channel tensor factors its texel x condition data (format/grid.h Method, whose values these are;
// a Tucker tensor reaches the GPU in its SVD form).
#define BTFX_METHOD_SVD 0u  // texel x texture
#define BTFX_METHOD_TPE3 1u // texel x view x light
#define BTFX_METHOD_TPE4 2u // texel x view x light theta x light phi

// One channel tensor of a compressed model, as decode_model.comp.glsl and the factored path find its
// arrays (engine/render/gpu_model.h). A polygon has `stride` tensors: its colour channels, then its alpha
// when the model has alpha. Offsets count elements of the model's int16 array (factors, DC) or float
// array (alphas, scales).
struct ModelTensor {
  uint method;            // BTFX_METHOD_SVD, BTFX_METHOD_TPE3 or BTFX_METHOD_TPE4
  uint terms;             // K
  uint factorOffset;      // int16: the texel mode's K rows of Nt values (each padded to BTFX_TEXEL_ROW_ALIGN; a
                          // multiple of it), then each further mode's K values per index
  uint scaleOffset;       // float: the K alphas, then K scales per mode, the texel mode's first
  uint dcOffset;          // int16: one DC value per texture; BTFX_NO_DC when the tensor has none
  float dcScale;          // DC = dcScale * q / 32767 (0 without DC)
  uint coefficientOffset; // the tensor's K + 1 RGBA texels in the factored path's coefficient buffer
  float constantValue;    // added to every value: 1 for the alpha of an opaque polygon, else 0
};
#define BTFX_NO_DC 0xffffffffu

// A texture to decode: polygon, view sample v = i_vtheta * N_vphi + i_vphi, light sample
// l = i_ltheta * N_lphi + i_lphi, and the cache slot it goes to.
struct DecodeRequest {
  uint polygon;
  uint view;
  uint light;
  uint slot;
};

// Push constants of decode_model.comp.glsl.
struct ModelDecodeConstants {
  uint texels;
  uint channels;   // tensors per polygon (the stride), all decoded into each slot
  uint views;      // N_vtheta * N_vphi
  uint lightTheta; // N_ltheta
  uint lightPhi;   // N_lphi
  uint requests;
  uint factorsLo; // device address of the model's int16 array (engine/render/gpu_model.h), low and high words
  uint factorsHi;
  uint colourChannels; // colour tensors per polygon; an alpha tensor follows them when channels exceeds this
  uint colourSpace;    // BTFX_COLOUR_RGB, or BTFX_COLOUR_LUM_CHROMA: turned back to RGB as decoded
};
// What a model's three colour channels hold (compress/colour_space.h).
#define BTFX_COLOUR_RGB 0u
#define BTFX_COLOUR_LUM_CHROMA 1u

// The decode path's texture cache (engine/vk/texel_buffer.h): slot s, texel t is RGBA32F texel
// s * texels + t, the first three colour channels in xyz (a grey model's in x) and alpha in w (1 where a
// texture has none), in camera codes; a fourth colour channel is not drawn and not cached.
#define BTFX_CACHE_COLOURS 3u

// The distinct textures one triangle's corners blend, for decode.vert.glsl: entry e < count holds a cache
// slot and that texture's weight at each of the three corners (0 where the corner does not use it; the
// fragment weights them with its barycentrics). Corners that share conditions (no deformation) share
// their nine textures, so a fragment reads 9 textures instead of 27.
#define BTFX_TRIANGLE_SAMPLES 27
struct TriangleSamples {
  uint slot[BTFX_TRIANGLE_SAMPLES];
  uint count;                         // entries in use (<= 27)
  vec4 weight[BTFX_TRIANGLE_SAMPLES]; // xyz: weight at corners 0, 1, 2; w unused
};

// The factored path's input for one triangle (factored_coefficients.comp.glsl): entry corner * 9 + n holds
// the texture (view sample * lights + light sample) and weight of sample n at the corner; entry 27 is unused.
struct TriangleConditions {
  uint texture[28];
  float weight[28];
};

// Push constants of factored_coefficients.comp.glsl. It writes, per channel tensor, the coefficients of
// term k at the three corners as one RGBA texel, coefficients[offset + k].xyz, with every factor but the
// texel mode's int16 values folded in, and the blended DC at [offset + K]: a fragment then sums K terms,
// one texel fetch per term (a texel buffer: on lavapipe one gather, where storage buffer reads at a
// per-fragment offset are a loop over the lanes per component).
struct FactorConstants {
  uint texels;
  uint channels;   // tensors per polygon (the stride)
  uint views;      // N_vtheta * N_vphi
  uint lightTheta; // N_ltheta
  uint lightPhi;   // N_lphi
  uint polygons;
  uint factorsLo; // device address of the model's int16 array, low and high words
  uint factorsHi;
};

// Push constants of both render paths' draws (decode.*.glsl, factored.*.glsl; draw_constants.h).
#define BTFX_NO_ALPHA 0xffffffffu
struct BtfModelConstants {
  mat4 objectToClip; // object (turntable) frame to Vulkan clip space
  uint texels;       // Nt = n (n + 1) / 2
  uint side;         // n, texels along an edge of the triangle lattice
  uint channels;     // colour channels (1 or 3)
  uint stride;       // channels per cache slot and tensors per polygon: colour, then alpha if the model has it
  uint alphaChannel; // where alpha is, or BTFX_NO_ALPHA to draw opaque (paper 5.2 blending off)
  uint factorsLo;    // factored path: device address of the model's int16 array, low and high words
  uint factorsHi;
  uint colourSpace;  // factored path: BTFX_COLOUR_RGB or BTFX_COLOUR_LUM_CHROMA (the decode path's cache is RGB)
  vec4 tint;         // rgb: the light's colour x intensity the textures are multiplied by (1 for the rig's lamp); a unused
};

#ifdef __cplusplus
static_assert(sizeof(MeshVertex) == 32);
static_assert(offsetof(MeshVertex, position) == 0 && offsetof(MeshVertex, normal) == 16);

static_assert(sizeof(LitMeshConstants) == 96);
static_assert(offsetof(LitMeshConstants, viewProjection) == 0 && offsetof(LitMeshConstants, lightDirection) == 64 &&
              offsetof(LitMeshConstants, albedo) == 80);
static_assert(sizeof(LitMeshConstants) <= 128, "push constants beyond the guaranteed 128 bytes");

static_assert(sizeof(PbrMeshConstants) == 128);
static_assert(offsetof(PbrMeshConstants, objectToWorld) == 64);
static_assert(sizeof(ShadowConstants) == 80);
static_assert(sizeof(ShadowLookup) == 96);
static_assert(offsetof(ShadowLookup, slot) == 64 && offsetof(ShadowLookup, params) == 80);
static_assert(sizeof(PbrLight) == 128);
static_assert(offsetof(PbrLight, shadow) == 32);
static_assert(sizeof(PbrShading) == 80 + 128 * BTFX_MAX_LIGHTS);
static_assert(sizeof(BtfShadow) == 96);
static_assert(offsetof(PbrShading, f0) == 16 && offsetof(PbrShading, cameraPosition) == 32 &&
              offsetof(PbrShading, ambient) == 48 && offsetof(PbrShading, lightCount) == 64 && offsetof(PbrShading, lights) == 80);

static_assert(sizeof(DecodeConstants) == 16);
static_assert(offsetof(DecodeConstants, texelCount) == 0 && offsetof(DecodeConstants, termCount) == 4 &&
              offsetof(DecodeConstants, conditionCount) == 8 && offsetof(DecodeConstants, pad0) == 12);

static_assert(sizeof(ModelTensor) == 32);
static_assert(offsetof(ModelTensor, method) == 0 && offsetof(ModelTensor, terms) == 4 &&
              offsetof(ModelTensor, factorOffset) == 8 && offsetof(ModelTensor, scaleOffset) == 12 &&
              offsetof(ModelTensor, dcOffset) == 16 && offsetof(ModelTensor, dcScale) == 20 &&
              offsetof(ModelTensor, coefficientOffset) == 24 && offsetof(ModelTensor, constantValue) == 28);

static_assert(sizeof(DecodeRequest) == 16);
static_assert(offsetof(DecodeRequest, polygon) == 0 && offsetof(DecodeRequest, view) == 4 &&
              offsetof(DecodeRequest, light) == 8 && offsetof(DecodeRequest, slot) == 12);

static_assert(sizeof(ModelDecodeConstants) == 40);
static_assert(offsetof(ModelDecodeConstants, texels) == 0 && offsetof(ModelDecodeConstants, channels) == 4 &&
              offsetof(ModelDecodeConstants, views) == 8 && offsetof(ModelDecodeConstants, lightTheta) == 12 &&
              offsetof(ModelDecodeConstants, lightPhi) == 16 && offsetof(ModelDecodeConstants, requests) == 20 &&
              offsetof(ModelDecodeConstants, factorsLo) == 24 && offsetof(ModelDecodeConstants, factorsHi) == 28 &&
              offsetof(ModelDecodeConstants, colourChannels) == 32 && offsetof(ModelDecodeConstants, colourSpace) == 36);

// std430: the uint array has stride 4, so count follows slot[26] and weight starts at the next 16 bytes.
static_assert(sizeof(TriangleSamples) == 544);
static_assert(offsetof(TriangleSamples, slot) == 0 && offsetof(TriangleSamples, count) == 108 &&
              offsetof(TriangleSamples, weight) == 112);

static_assert(sizeof(TriangleConditions) == 224);
static_assert(offsetof(TriangleConditions, texture) == 0 && offsetof(TriangleConditions, weight) == 112);

static_assert(sizeof(FactorConstants) == 32);
static_assert(offsetof(FactorConstants, texels) == 0 && offsetof(FactorConstants, channels) == 4 &&
              offsetof(FactorConstants, views) == 8 && offsetof(FactorConstants, lightTheta) == 12 &&
              offsetof(FactorConstants, lightPhi) == 16 && offsetof(FactorConstants, polygons) == 20 &&
              offsetof(FactorConstants, factorsLo) == 24 && offsetof(FactorConstants, factorsHi) == 28);

static_assert(sizeof(BtfModelConstants) == 112);
static_assert(offsetof(BtfModelConstants, objectToClip) == 0 && offsetof(BtfModelConstants, texels) == 64 &&
              offsetof(BtfModelConstants, side) == 68 && offsetof(BtfModelConstants, channels) == 72 &&
              offsetof(BtfModelConstants, stride) == 76 && offsetof(BtfModelConstants, alphaChannel) == 80 &&
              offsetof(BtfModelConstants, factorsLo) == 84 && offsetof(BtfModelConstants, factorsHi) == 88 &&
              offsetof(BtfModelConstants, colourSpace) == 92 && offsetof(BtfModelConstants, tint) == 96);
static_assert(sizeof(BtfModelConstants) <= 128, "push constants beyond the guaranteed 128 bytes");
} // namespace btfx::gpu
#endif

#endif
