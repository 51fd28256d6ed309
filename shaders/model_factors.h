// GLSL: a compressed model's int16 numbers (factors and DC, engine/render/gpu_model.h), reached by buffer
// device address so that a model may exceed the 128 MiB one storage-buffer binding spans on lavapipe.
// Every pass that reads them has the address in its push constants, as the words factorsLo, factorsHi
// (layout.h); modelNumbers turns them into the array.
#ifndef BTFX_SHADERS_MODEL_FACTORS_H
#define BTFX_SHADERS_MODEL_FACTORS_H

#include "layout.h"

#extension GL_EXT_shader_16bit_storage : require
#extension GL_EXT_shader_explicit_arithmetic_types_int16 : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

layout(buffer_reference, std430, buffer_reference_align = 2) readonly buffer Int16Array { int16_t v[]; };

// The model's int16 array at the device address whose low and high words are lo, hi.
Int16Array modelNumbers(uint lo, uint hi) { return Int16Array(uvec2(lo, hi)); }

// Int16 values from one term's texel row to the next (layout.h BTFX_TEXEL_ROW_ALIGN).
uint texelRowStride(uint texels) { return (texels + BTFX_TEXEL_ROW_ALIGN - 1u) / BTFX_TEXEL_ROW_ALIGN * BTFX_TEXEL_ROW_ALIGN; }

#endif
