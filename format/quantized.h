#pragma once
// 16-bit storage of the numbers a compressed model holds (the paper assumes 2-byte numbers): every factor
// vector is int16 values q with a float scale s, x ~ s * q / 32767, s = max |x|; coefficients and scales
// are float32. Beyond the paper, an expansion's codes may take fewer bits in the file (12, 10 or 8): a
// b-bit code c is held in memory as q = c * 2^(16 - b) with its vector's scale adjusted, so x ~ s * q / 32767
// at every depth and readers see one form. compress/quantize.h turns expansions into this form; format/tucker_terms.h and the engine
// read it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace btfx::format {

constexpr double kQuantMax = 32767.0; // int16 range, symmetric so that -x quantises to -q

// Rank-1 terms: alpha_r x_r^0 (x) x_r^1 (x) ..., each vector quantised with its own scale.
struct QuantizedExpansion {
  uint32_t bits = 16; // bits per stored code: 16, 12, 10 or 8 (kCodeBits)
  std::vector<size_t> dims;
  std::vector<float> alpha;               // per term
  std::vector<std::vector<int16_t>> q;    // q[m]: terms x dims[m], term-major
  std::vector<std::vector<float>> scales; // scales[m]: per term
  size_t terms() const { return alpha.size(); }
};

// DC values, one per texture: int16 with one float scale per channel tensor (2 bytes per texture), or
// factored (beyond the paper): DC[v * L + l] = sum_k alpha_k x_k^0[v] x_k^1[l] over `factors`, dims
// {views V, lights L}, quantised like any expansion (2 (V + L) + 12 bytes per term). A factored DC's q and
// scale hold its expansion quantised as a dense DC (expandDc): the compressor and every reader use that.
struct QuantizedDc {
  float scale = 0;
  std::vector<int16_t> q;
  QuantizedExpansion factors; // no terms for a dense DC
  bool factored() const { return factors.terms() > 0; }
};

// Sets dc.q and dc.scale from dc.factors: the expansion summed in double in term order, then quantised.
// The same bytes on every machine.
void expandDc(QuantizedDc& dc);
// Bytes a DC takes in a model file: 0 without one; 2 per texture and the scale, dense; factored, its
// int16 vectors (padded to 4 bytes) and 3 floats per term.
size_t dcBytes(const QuantizedDc& dc);

// A Tucker tensor (compress/tucker.h): three bases and a core.
struct QuantizedTucker {
  std::vector<size_t> dims, ranks;        // packed mode sizes (Nt, views, lights) and kept ranks
  std::vector<std::vector<int16_t>> q;    // q[m]: ranks[m] x dims[m], one basis vector (column of U_m) per row
  std::vector<std::vector<float>> scales; // scales[m][k]: U_m[i][k] = scales[m][k] * q[m][k][i] / 32767
  std::vector<int16_t> core;              // [k0][k1][k2]
  std::vector<float> coreScales;          // per k0: G[k0][k1][k2] = coreScales[k0] * core[...] / 32767
  size_t coreSize() const { return ranks.empty() ? 0 : ranks[0] * ranks[1] * ranks[2]; }
};

// Stored bytes of a Tucker channel: 2 per factor and core element, 4 per scale.
size_t tuckerBytes(const QuantizedTucker& t);

// The depths a stored code may take, fewest bytes first.
constexpr uint32_t kCodeBits[] = {8, 10, 12, 16};
constexpr bool validCodeBits(uint32_t bits) { return bits == 8 || bits == 10 || bits == 12 || bits == 16; }

// The scale of a vector for `bits`-bit codes: max |x| as float at 16 bits; at fewer, max |x| times 32767 over
// the largest in-memory code (2^(b-1) - 1) 2^(16-b), so that the largest code decodes to max |x|.
float vectorScale(const double* x, size_t n, uint32_t bits = 16);
// x as an int16 code under `scale` (0 when the scale is 0), rounded to nearest and clamped; at fewer than
// 16 bits, a multiple of 2^(16 - bits).
int16_t quantizeValue(double x, float scale, uint32_t bits = 16);
// Bytes of an expansion in a model file: its codes packed at `bits` (rounded up to a whole byte), then 4
// per coefficient and per scale.
size_t expansionBytes(const QuantizedExpansion& e);

} // namespace btfx::format
