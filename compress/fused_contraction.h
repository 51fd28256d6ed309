#pragma once
// The power method's one pass over a float residual R (rows x cols, row-major; paper section 4): both
// contractions an outer iteration needs, u = R k and m = R^T u, with an optional rank-1 deflation
// R -= p q^T applied to each row first. Rows go four at a time: their dot products with k, then their
// sum weighted by u into m while they are still in L1, so R is read from L2 once where two matrix-vector
// products (and a deflation pass) read it two or three times.
#include <cstddef>

namespace btfx::compress {

// Sets u[i] = row_i . k and m = sum_i u[i] row_i (m is overwritten). With p and q non-null, every row is
// first replaced by row_i - p[i] q. Sums are in float, in a fixed order (independent of threads and
// alignment). u has `rows` values; k, m and q have `cols`.
void contractRowsBoth(float* r, size_t rows, size_t cols, const float* k, float* u, float* m, const float* p,
                      const float* q);

} // namespace btfx::compress
