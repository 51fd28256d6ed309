#pragma once
// The one sRGB transfer function (IEC 61966-2-1) of btfx's C++ code; shaders/srgb.h is its GLSL twin.
// Each function keeps the precision of its argument (float for pixels, double for tables), so callers
// round as they always did.
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>

namespace btfx::image {

// An sRGB-encoded value in [0, 1] to linear light.
template <std::floating_point T>
T srgbToLinear(T encoded) {
  return encoded <= T(0.04045) ? encoded / T(12.92) : std::pow((encoded + T(0.055)) / T(1.055), T(2.4));
}

// Linear light to sRGB encoding, not clamped: values past 1 (EXR highlights) continue the curve.
template <std::floating_point T>
T srgbEncode(T linear) {
  return linear <= T(0.0031308) ? T(12.92) * linear : T(1.055) * std::pow(linear, T(1) / T(2.4)) - T(0.055);
}

// Linear light clamped to [0, 1], then encoded.
template <std::floating_point T>
T linearToSrgb(T linear) {
  return srgbEncode(std::clamp(linear, T(0), T(1)));
}

// 8-bit sRGB code of a linear value, rounded to nearest, clamped to [0, 255].
inline uint8_t linearToSrgb8(float linear) { return uint8_t(std::lround(linearToSrgb(linear) * 255.0f)); }

// 8-bit code of a linear quantity in [0, 1] (alpha: coverage is not sRGB-encoded), rounded, clamped.
inline uint8_t unorm8(float linear) { return uint8_t(std::lround(std::clamp(linear, 0.0f, 1.0f) * 255.0f)); }

// The linear value of every 8-bit sRGB code (computed in double): what 8-bit PNG samples and 8-bit sRGB
// render targets decode to. linearToSrgb8 of an entry gives its code back.
inline const std::array<float, 256>& srgb8ToLinearTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int c = 0; c < 256; ++c) t[size_t(c)] = float(srgbToLinear(c / 255.0));
    return t;
  }();
  return table;
}

// The float constants are the ones the float literals name (no double rounding), so float callers get
// the bytes they had when each wrote its own formula.
static_assert(float(0.04045) == 0.04045f && float(12.92) == 12.92f && float(0.055) == 0.055f &&
              float(1.055) == 1.055f && float(2.4) == 2.4f && float(0.0031308) == 0.0031308f);

} // namespace btfx::image
