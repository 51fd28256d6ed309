#pragma once
// Small tensors with known structure for the compress tests.
#include <cmath>
#include <cstdint>
#include <vector>

#include "compress/expansion.h"
#include "compress/tensor.h"

namespace btfx::compress::test {

inline double pseudoRandom(uint64_t& s) {
  s = s * 6364136223846793005ULL + 1442695040888963407ULL;
  return double(s >> 11) * 0x1.0p-53 * 2 - 1;
}

inline std::vector<double> randomUnit(size_t n, uint64_t& s) {
  std::vector<double> v(n);
  double norm = 0;
  for (double& x : v) {
    x = pseudoRandom(s);
    norm += x * x;
  }
  for (double& x : v) x /= std::sqrt(norm);
  return v;
}

// Orthonormal columns by Gram-Schmidt of random vectors: r vectors of length n (r <= n).
inline std::vector<std::vector<double>> orthonormal(size_t n, size_t r, uint64_t& s) {
  std::vector<std::vector<double>> q;
  while (q.size() < r) {
    std::vector<double> v = randomUnit(n, s);
    for (const auto& u : q) {
      double d = 0;
      for (size_t i = 0; i < n; ++i) d += u[i] * v[i];
      for (size_t i = 0; i < n; ++i) v[i] -= d * u[i];
    }
    double norm = 0;
    for (double x : v) norm += x * x;
    for (double& x : v) x /= std::sqrt(norm);
    q.push_back(v);
  }
  return q;
}

// sum_r weights[r] x_r^0 (x) x_r^1 (x) ..., with orthonormal (or merely random) factors per mode.
inline Expansion lowRank(const std::vector<size_t>& dims, const std::vector<double>& weights, bool orthogonal,
                         uint64_t seed) {
  Expansion e(dims);
  std::vector<std::vector<std::vector<double>>> perMode;
  for (size_t d : dims) {
    if (orthogonal) {
      perMode.push_back(orthonormal(d, weights.size(), seed));
    } else {
      std::vector<std::vector<double>> m;
      for (size_t r = 0; r < weights.size(); ++r) m.push_back(randomUnit(d, seed));
      perMode.push_back(m);
    }
  }
  for (size_t r = 0; r < weights.size(); ++r) {
    std::vector<std::vector<double>> v;
    for (size_t m = 0; m < dims.size(); ++m) v.push_back(perMode[m][r]);
    e.append(weights[r], v);
  }
  return e;
}

inline Tensor toTensor(const Expansion& e) {
  Tensor t(e.dims);
  accumulate(e, e.terms(), 1.0, t);
  return t;
}

} // namespace btfx::compress::test
