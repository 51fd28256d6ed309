#pragma once
// 16-bit storage of an expansion (issue 5 item 7; the paper assumes 2-byte numbers): every factor
// vector becomes int16 values q with a float scale s, x ~ s * q / 32767, s = max |x|; coefficients and
// scales are float32. The stopping rule is checked on the dequantised expansion, never assumed.
#include <cstdint>
#include <vector>

#include "compress/expansion.h"

namespace btfx::compress {

constexpr double kQuantMax = 32767.0; // int16 range, symmetric so that -x quantises to -q

struct QuantizedExpansion {
  std::vector<size_t> dims;
  std::vector<float> alpha;               // per term
  std::vector<std::vector<int16_t>> q;    // q[m]: terms x dims[m], term-major
  std::vector<std::vector<float>> scales; // scales[m]: per term
  size_t terms() const { return alpha.size(); }
};

// Quantises every vector of `e` with its own scale. Non-finite input is a programmer error (checked
// upstream).
QuantizedExpansion quantize(const Expansion& e);

// The expansion the stored numbers decode to, in double (what a reader reconstructs).
Expansion dequantize(const QuantizedExpansion& q);

// DC values stored as int16 with one float scale per channel tensor (2 bytes per texture).
struct QuantizedDc {
  float scale = 0;
  std::vector<int16_t> q;
};
QuantizedDc quantizeDc(const std::vector<double>& dc);
std::vector<double> dequantizeDc(const QuantizedDc& dc);

} // namespace btfx::compress
