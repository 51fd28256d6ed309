#pragma once
// A dense real tensor of any order, the working form of one polygon's texture set for one colour channel.
// Elements are doubles (the paper's 0..255 data as well as HDR data at 1e-30 or 1e30 scale keep their
// squares in range); the last index runs fastest: element (i0, ..., i_{d-1}) lives at
// ((i0 * n1 + i1) * n2 + ...) * n_{d-1} + i_{d-1}.
#include <cstddef>
#include <span>
#include <vector>

namespace btfx::compress {

struct Tensor {
  std::vector<size_t> dims; // size of each mode; at least one mode
  std::vector<double> data; // product(dims) elements
  // Optional float copy of data. When present, contractAllBut makes its one pass over the tensor in
  // float (twice the SIMD width, half the memory traffic; sums over at most one mode, so the relative
  // error stays near 1e-7 * sqrt(mode size)). Error norms never use it.
  std::vector<float> single;

  Tensor() = default;
  explicit Tensor(std::vector<size_t> modeSizes);
  size_t order() const { return dims.size(); }
  // A float-only tensor (data empty, single set) is a search's working residual (power_method.cpp).
  size_t size() const { return data.empty() ? single.size() : data.size(); }
  void makeSingle() { single.assign(data.begin(), data.end()); }
};

// Product of dims; 1 for an empty list.
size_t elementCount(std::span<const size_t> dims);

// Sum of squared elements, accumulated in double with vectorised partial sums. Double keeps squares of
// 1e-30 and 1e30 data in range.
double squaredNorm(std::span<const double> values);

// A power of two near 1 / RMS for `count` values of summed square `squared` (1 when it is 0): float
// copies scaled by it keep their squares and products near 1 whatever the data's scale (HDR samples of
// 1e-30 or 1e30), and scaling by a power of two changes no rounding.
double unitRmsScale(double squared, size_t count);

// Contracts `a` with one unit vector per mode except `mode`:
//   out[i] = sum over all other indices of a[..., i, ...] * prod_{m != mode} x[m][i_m].
// x[m] must hold dims[m] values for every m != mode (x[mode] is ignored); out receives dims[mode]
// values. Cost: one pass over `a` plus passes over ever smaller partial results. `scratch` is reused
// between calls to avoid allocation.
void contractAllBut(const Tensor& a, std::span<const double* const> x, size_t mode, std::span<double> out,
                    std::vector<double>& scratch);

// Dot product of two equally long spans, accumulated in double.
double dot(std::span<const double> a, std::span<const double> b);

// Turns row[0, len) into its outer product with v, row[i * |v| + j] = row[i] v[j], in place (row must
// hold len * |v| values); returns the new length. Chained over modes it forms a Kronecker product.
size_t outerProductInPlace(double* row, size_t len, std::span<const double> v);

} // namespace btfx::compress
