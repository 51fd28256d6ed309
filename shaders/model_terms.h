// GLSL helpers shared by the shaders that decode a compressed model's terms (decode_model.comp.glsl,
// factor_coefficients.comp.glsl). Include after declaring the float buffer `f` (alphas and scales) and the
// push-constant block `pc` (see model_factors.h).
#ifndef BTFX_SHADERS_MODEL_TERMS_H
#define BTFX_SHADERS_MODEL_TERMS_H

#include "model_factors.h"

const float kInvQuant = 1.0 / 32767.0;

// Where one texture's condition lies in each non-texel mode of a tensor (compress/packing.h):
// svd: the texture; tpe3: view, light; tpe4: view, light theta, light phi.
struct TermModes {
  uint count;          // modes including the texel mode: 2, 3 or 4
  uint base1, dim1, idx1;
  uint base2, dim2, idx2;
  uint base3, idx3;    // dim3 = lightPhi
  uint fBase, terms, lightPhi;
};

TermModes termModes(ModelTensor e, uint texels, uint views, uint lightTheta, uint lightPhi, uint view, uint light) {
  uint method = e.header.x, terms = e.header.y;
  uint lights = lightTheta * lightPhi;
  TermModes m;
  m.count = method == 0u ? 2u : (method == 1u ? 3u : 4u);
  m.dim1 = method == 0u ? views * lights : views;
  m.idx1 = method == 0u ? view * lights + light : view;
  m.dim2 = method == 1u ? lights : lightTheta;
  m.idx2 = method == 1u ? light : light / lightPhi;
  m.idx3 = light % lightPhi;
  m.base1 = e.header.z + terms * texels;
  m.base2 = m.base1 + terms * m.dim1;
  m.base3 = m.base2 + terms * m.dim2;
  m.fBase = e.header.w;
  m.terms = terms;
  m.lightPhi = lightPhi;
  return m;
}

// Term k's factor for the condition: alpha_k times every non-texel mode's value, with their scales.
float conditionFactor(TermModes m, uint k) {
  uint terms = m.terms;
  float v = f[m.fBase + k] * f[m.fBase + 2u * terms + k] * float(Q(m.base1 + k * m.dim1 + m.idx1)) * kInvQuant;
  if (m.count >= 3u) v *= f[m.fBase + 3u * terms + k] * float(Q(m.base2 + k * m.dim2 + m.idx2)) * kInvQuant;
  if (m.count == 4u) v *= f[m.fBase + 4u * terms + k] * float(Q(m.base3 + k * m.lightPhi + m.idx3)) * kInvQuant;
  return v;
}

// Term k's texel value at texel t: scale times the int16 value.
float texelFactor(ModelTensor e, uint texels, uint k, uint t) {
  return f[e.header.w + e.header.y + k] * float(Q(e.header.z + k * texels + t)) * kInvQuant;
}

// The texture's DC (its mean over texels; 0 when the tensor has none) plus the tensor's constant.
float textureDc(ModelTensor e, uint texture) {
  float dc = e.dc.x == BTFX_NO_DC ? 0.0 : uintBitsToFloat(e.dc.y) * float(Q(e.dc.x + texture)) * kInvQuant;
  return dc + uintBitsToFloat(e.dc.w);
}

#endif
