// GLSL: the push constants of both render paths' draws (decode.*.glsl, factored.*.glsl), `pc`.
#ifndef BTFX_SHADERS_DRAW_CONSTANTS_H
#define BTFX_SHADERS_DRAW_CONSTANTS_H

#include "layout.h"

layout(push_constant) uniform Constants { BtfModelConstants pc; };

#endif
