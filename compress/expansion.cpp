#include "compress/expansion.h"

#include <cassert>

#include <Eigen/Core>

namespace btfx::compress {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Expansion::Expansion(std::vector<size_t> modeSizes) : dims(std::move(modeSizes)), factors(dims.size()) {}

void Expansion::append(double coefficient, std::span<const std::vector<double>> vectors) {
  assert(vectors.size() == dims.size());
  alpha.push_back(coefficient);
  for (size_t m = 0; m < dims.size(); ++m) {
    assert(vectors[m].size() == dims[m]);
    factors[m].insert(factors[m].end(), vectors[m].begin(), vectors[m].end());
  }
}

void Expansion::truncate(size_t count) {
  if (count >= terms()) return;
  alpha.resize(count);
  for (size_t m = 0; m < dims.size(); ++m) factors[m].resize(count * dims[m]);
}

void accumulate(const Expansion& e, size_t terms, double sign, Tensor& out) {
  assert(out.dims == e.dims && terms <= e.terms());
  if (terms == 0) return;
  // Mode 0 against everything else: out(0, rest) += U (n0 x K) * C (K x rest), where C's row r is
  // alpha_r times the outer product of the other modes' vectors.
  const size_t n0 = e.dims[0];
  const size_t rest = out.size() / n0;
  RowMatrix c(static_cast<Eigen::Index>(terms), static_cast<Eigen::Index>(rest));
  for (size_t r = 0; r < terms; ++r) {
    double* row = c.row(Eigen::Index(r)).data();
    row[0] = sign * e.alpha[r];
    size_t len = 1;
    for (size_t m = 1; m < e.order(); ++m) len = outerProductInPlace(row, len, e.factor(m, r));
  }
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>> u(
      e.factors[0].data(), Eigen::Index(n0), Eigen::Index(terms)); // term-major = column per term
  Eigen::Map<RowMatrix> o(out.data.data(), Eigen::Index(n0), Eigen::Index(rest));
  o.noalias() += u * c;
}

double residualSquared(const Tensor& a, const Expansion& e, size_t terms) {
  Tensor r;
  r.dims = a.dims;
  r.data = a.data; // not the float copy
  accumulate(e, terms, -1.0, r);
  return squaredNorm(r.data);
}

} // namespace btfx::compress
