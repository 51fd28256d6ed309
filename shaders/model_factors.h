// GLSL: a compressed model's int16 numbers (factors and DC, engine/gpu_model.h), reached by buffer device
// address so that a model may exceed the 128 MiB one storage-buffer binding spans on lavapipe. Include
// after declaring a push-constant block `pc` with factorsLo / factorsHi (shaders/layout.h).
#ifndef BTFX_SHADERS_MODEL_FACTORS_H
#define BTFX_SHADERS_MODEL_FACTORS_H

#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

layout(buffer_reference, std430, buffer_reference_align = 2) readonly buffer Int16Array { int16_t v[]; };
// The model's int16 number i.
#define Q(i) (Int16Array(uvec2(pc.factorsLo, pc.factorsHi)).v[i])

#endif
