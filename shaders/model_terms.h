// GLSL helpers shared by the shaders that decode a compressed model's terms (decode_model.comp.glsl,
// factored_coefficients.comp.glsl). Declares the model's float array `f` (alphas and scales), binding 1 of
// set 0 in both; the int16 array q comes from the push constants' address (model_factors.h).
#ifndef BTFX_SHADERS_MODEL_TERMS_H
#define BTFX_SHADERS_MODEL_TERMS_H

#include "layout.h"
#include "model_factors.h"

layout(std430, set = 0, binding = 1) readonly buffer Floats { float f[]; };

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
  uint method = e.method, terms = e.terms;
  uint lights = lightTheta * lightPhi;
  TermModes m;
  m.count = method == BTFX_METHOD_SVD ? 2u : (method == BTFX_METHOD_TPE3 ? 3u : 4u);
  m.dim1 = method == BTFX_METHOD_SVD ? views * lights : views;
  m.idx1 = method == BTFX_METHOD_SVD ? view * lights + light : view;
  m.dim2 = method == BTFX_METHOD_TPE3 ? lights : lightTheta;
  m.idx2 = method == BTFX_METHOD_TPE3 ? light : light / lightPhi;
  m.idx3 = light % lightPhi;
  m.base1 = e.factorOffset + terms * texelRowStride(texels);
  m.base2 = m.base1 + terms * m.dim1;
  m.base3 = m.base2 + terms * m.dim2;
  m.fBase = e.scaleOffset;
  m.terms = terms;
  m.lightPhi = lightPhi;
  return m;
}

// Term k's factor for the condition: alpha_k times every non-texel mode's value, with their scales.
float conditionFactor(Int16Array q, TermModes m, uint k) {
  uint terms = m.terms;
  float v = f[m.fBase + k] * f[m.fBase + 2u * terms + k] * float(q.v[m.base1 + k * m.dim1 + m.idx1]) * kInvQuant;
  if (m.count >= 3u) v *= f[m.fBase + 3u * terms + k] * float(q.v[m.base2 + k * m.dim2 + m.idx2]) * kInvQuant;
  if (m.count == 4u) v *= f[m.fBase + 4u * terms + k] * float(q.v[m.base3 + k * m.lightPhi + m.idx3]) * kInvQuant;
  return v;
}

// The scale of term k's texel vector.
float texelFactorScale(ModelTensor e, uint k) { return f[e.scaleOffset + e.terms + k]; }

// Term k's texel value at texel t: scale times the int16 value.
float texelFactor(Int16Array q, ModelTensor e, uint texels, uint k, uint t) {
  return texelFactorScale(e, k) * float(q.v[e.factorOffset + k * texelRowStride(texels) + t]) * kInvQuant;
}

// The texture's DC (its mean over texels; 0 when the tensor has none) plus the tensor's constant.
float textureDc(Int16Array q, ModelTensor e, uint texture) {
  float dc = e.dcOffset == BTFX_NO_DC ? 0.0 : e.dcScale * float(q.v[e.dcOffset + texture]) * kInvQuant;
  return dc + e.constantValue;
}

#endif
