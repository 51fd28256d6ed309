#include "compress/fused_contraction.h"

#include <algorithm>
#include <cstring>

namespace btfx::compress {
namespace {

// Eight floats as one value (GCC and Clang vector extensions): AVX with x86-64-v3, two SSE registers on
// the baseline. Loads and stores go through memcpy, so no alignment is assumed.
typedef float Lanes __attribute__((vector_size(32)));
constexpr size_t kLanes = 8;
constexpr size_t kBlock = 4; // rows per block: 4 rows of the paper's 36 x 50 core are 29 kB, within L1

Lanes load(const float* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void store(float* p, Lanes v) { std::memcpy(p, &v, sizeof v); }

float sumLanes(Lanes v) {
  float s = 0;
  for (size_t l = 0; l < kLanes; ++l) s += v[l];
  return s;
}

// Rows [first, first + count) of one block, count <= kBlock.
template <size_t Count>
void block(float* r, size_t first, size_t cols, const float* k, float* u, float* m, const float* p, const float* q) {
  float* row[Count];
  for (size_t b = 0; b < Count; ++b) row[b] = r + (first + b) * cols;
  const size_t whole = cols / kLanes * kLanes;
  Lanes s[Count] = {};
  float tail[Count] = {};
  if (p) {
    for (size_t j = 0; j < whole; j += kLanes) {
      const Lanes kj = load(k + j), qj = load(q + j);
      for (size_t b = 0; b < Count; ++b) {
        const Lanes x = load(row[b] + j) - p[first + b] * qj;
        store(row[b] + j, x);
        s[b] += x * kj;
      }
    }
    for (size_t j = whole; j < cols; ++j)
      for (size_t b = 0; b < Count; ++b) {
        row[b][j] -= p[first + b] * q[j];
        tail[b] += row[b][j] * k[j];
      }
  } else {
    for (size_t j = 0; j < whole; j += kLanes) {
      const Lanes kj = load(k + j);
      for (size_t b = 0; b < Count; ++b) s[b] += load(row[b] + j) * kj;
    }
    for (size_t j = whole; j < cols; ++j)
      for (size_t b = 0; b < Count; ++b) tail[b] += row[b][j] * k[j];
  }
  float t[Count];
  for (size_t b = 0; b < Count; ++b) u[first + b] = t[b] = sumLanes(s[b]) + tail[b];
  for (size_t j = 0; j < whole; j += kLanes) {
    Lanes a = t[0] * load(row[0] + j);
    for (size_t b = 1; b < Count; ++b) a += t[b] * load(row[b] + j);
    store(m + j, load(m + j) + a);
  }
  for (size_t j = whole; j < cols; ++j)
    for (size_t b = 0; b < Count; ++b) m[j] += t[b] * row[b][j];
}

} // namespace

void contractRowsBoth(float* r, size_t rows, size_t cols, const float* k, float* u, float* m, const float* p,
                      const float* q) {
  std::fill(m, m + cols, 0.0f);
  size_t i = 0;
  for (; i + kBlock <= rows; i += kBlock) block<kBlock>(r, i, cols, k, u, m, p, q);
  for (; i < rows; ++i) block<1>(r, i, cols, k, u, m, p, q);
}

} // namespace btfx::compress
