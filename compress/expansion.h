#pragma once
// A sum of rank-1 terms, the output of every btfx method:
//   A ~ sum_r alpha_r  x_r^0 (x) x_r^1 (x) ... (x) x_r^{d-1}
// with unit vectors x_r^m and alpha_r >= 0. An SVD is the d = 2 case (alpha = singular value); 3D and
// 4D tensor product expansions (paper eq. 1) are d = 3 and 4.
#include <cstddef>
#include <span>
#include <vector>

#include "compress/tensor.h"

namespace btfx::compress {

struct Expansion {
  std::vector<size_t> dims;                 // mode sizes of the approximated tensor
  std::vector<double> alpha;                // one coefficient per term
  std::vector<std::vector<double>> factors; // factors[m]: terms x dims[m], term-major

  Expansion() = default;
  explicit Expansion(std::vector<size_t> modeSizes);
  size_t terms() const { return alpha.size(); }
  size_t order() const { return dims.size(); }
  std::span<const double> factor(size_t mode, size_t term) const {
    return {factors[mode].data() + term * dims[mode], dims[mode]};
  }
  // Appends a term; vectors[m] must hold dims[m] values.
  void append(double coefficient, std::span<const std::vector<double>> vectors);
  // Keeps the first `count` terms.
  void truncate(size_t count);
};

// Adds the expansion's first `terms` terms into `out` (which has the expansion's dims) times `sign`:
// out += sign * sum_r alpha_r x_r^0 (x) ... . Cost terms * size, done as a matrix product.
void accumulate(const Expansion& e, size_t terms, double sign, Tensor& out);

// ||a - e||_F^2 over the first `terms` terms, computed from the residual itself (never from norm
// identities, which cancel), accumulated in double.
double residualSquared(const Tensor& a, const Expansion& e, size_t terms);

} // namespace btfx::compress
