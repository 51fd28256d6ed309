#pragma once
// 16-bit storage of an expansion (the paper assumes 2-byte numbers): every factor
// vector becomes int16 values q with a float scale s, x ~ s * q / 32767, s = max |x|; coefficients and
// scales are float32. The stopping rule is checked on the dequantised expansion, never assumed.
#include <cstdint>
#include <vector>

#include "compress/expansion.h"
#include "format/quantized.h"

namespace btfx::compress {

using format::kQuantMax;
using format::QuantizedDc;
using format::QuantizedExpansion;

// Quantises every vector of `e` with its own scale to `bits`-bit codes (format::kCodeBits). Non-finite
// input is a programmer error (checked upstream).
QuantizedExpansion quantize(const Expansion& e, uint32_t bits = 16);

// The expansion the stored numbers decode to, in double (what a reader reconstructs).
Expansion dequantize(const QuantizedExpansion& q);

// DC values as int16 with one float scale per channel tensor (2 bytes per texture).
QuantizedDc quantizeDc(const std::vector<double>& dc);
std::vector<double> dequantizeDc(const QuantizedDc& dc);

} // namespace btfx::compress
