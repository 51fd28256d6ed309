#include "compress/tensor.h"

#include <cassert>
#include <cmath>

#include <Eigen/Core>

namespace btfx::compress {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Tensor::Tensor(std::vector<size_t> modeSizes) : dims(std::move(modeSizes)), data(elementCount(dims), 0.0) {}

size_t elementCount(std::span<const size_t> dims) {
  size_t n = 1;
  for (size_t d : dims) n *= d;
  return n;
}

double squaredNorm(std::span<const double> values) {
  // Eigen's vectorised reduction keeps several partial sums (blocked, close to pairwise), so its
  // relative error stays near 1e-15 even over millions of squares; a plain running sum would not.
  return Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(values.size())).squaredNorm();
}

double unitRmsScale(double squared, size_t count) {
  int exponent = 0;
  if (squared > 0 && count > 0) std::frexp(std::sqrt(squared / double(count)), &exponent);
  return std::ldexp(1.0, -exponent);
}

double dot(std::span<const double> a, std::span<const double> b) {
  assert(a.size() == b.size());
  return Eigen::Map<const Eigen::VectorXd>(a.data(), Eigen::Index(a.size()))
      .dot(Eigen::Map<const Eigen::VectorXd>(b.data(), Eigen::Index(b.size())));
}

size_t outerProductInPlace(double* row, size_t len, std::span<const double> v) {
  const size_t n = v.size();
  for (size_t i = len; i-- > 0;) { // from the back, so nothing is overwritten before it is read
    const double s = row[i];
    for (size_t j = n; j-- > 0;) row[i * n + j] = s * v[j];
  }
  return len * n;
}

void contractAllBut(const Tensor& a, std::span<const double* const> x, size_t mode, std::span<double> out,
                    std::vector<double>& scratch) {
  const size_t d = a.order();
  assert(x.size() == d && mode < d && out.size() == a.dims[mode]);
  if (mode == 0 && d >= 3) {
    // The texel mode: one (n0 x rest) matrix times the Kronecker product of the other vectors. Rows as
    // long as the rest vectorise better than the trailing-mode products' short ones (n_last long).
    const size_t n0 = a.dims[0], rest = a.size() / n0;
    thread_local std::vector<double> kron;
    kron.resize(rest);
    kron[0] = 1.0;
    size_t len = 1;
    for (size_t k = 1; k < d; ++k) len = outerProductInPlace(kron.data(), len, {x[k], a.dims[k]});
    Eigen::Map<Eigen::VectorXd> o(out.data(), Eigen::Index(n0));
    if (!a.single.empty()) {
      using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
      Eigen::Map<const RowMatrixF> mat(a.single.data(), Eigen::Index(n0), Eigen::Index(rest));
      const Eigen::VectorXf v = Eigen::Map<const Eigen::VectorXd>(kron.data(), Eigen::Index(rest)).cast<float>();
      o = (mat * v).cast<double>();
    } else {
      o.noalias() = Eigen::Map<const RowMatrix>(a.data.data(), Eigen::Index(n0), Eigen::Index(rest)) *
                    Eigen::Map<const Eigen::VectorXd>(kron.data(), Eigen::Index(rest));
    }
    return;
  }
  // Trailing modes first: each is a row-major (rest x n_last) matrix times a vector.
  size_t rows = a.size();
  const double* src = a.data.data();
  thread_local std::vector<double> buffer; // the partial result's other half (no allocation per call)
  bool inScratch = false;
  size_t m = d;
  if (!a.single.empty() && mode + 1 < d) { // the one full pass, in float
    using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const size_t n = a.dims[--m];
    rows /= n;
    Eigen::Map<const RowMatrixF> mat(a.single.data(), Eigen::Index(rows), Eigen::Index(n));
    const Eigen::VectorXf v = Eigen::Map<const Eigen::VectorXd>(x[m], Eigen::Index(n)).cast<float>();
    thread_local Eigen::VectorXf partial;
    partial.noalias() = mat * v;
    scratch.resize(rows);
    Eigen::Map<Eigen::VectorXd>(scratch.data(), Eigen::Index(rows)) = partial.cast<double>();
    src = scratch.data();
    inScratch = true;
  }
  while (m-- > mode + 1) {
    const size_t n = a.dims[m];
    rows /= n;
    Eigen::Map<const RowMatrix> mat(src, Eigen::Index(rows), Eigen::Index(n));
    Eigen::Map<const Eigen::VectorXd> v(x[m], Eigen::Index(n));
    std::vector<double>& dst = inScratch ? buffer : scratch;
    dst.resize(rows);
    Eigen::Map<Eigen::VectorXd>(dst.data(), Eigen::Index(rows)).noalias() = mat * v;
    src = dst.data();
    if (inScratch) std::swap(buffer, scratch); // keep the newest in scratch
    else inScratch = true;
    src = scratch.data();
  }
  // Leading modes next: each is a vector times a row-major (n_first x rest) matrix.
  size_t cols = rows;
  for (size_t k = 0; k < mode; ++k) {
    const size_t n = a.dims[k];
    cols /= n;
    Eigen::Map<const RowMatrix> mat(src, Eigen::Index(n), Eigen::Index(cols));
    Eigen::Map<const Eigen::VectorXd> v(x[k], Eigen::Index(n));
    std::vector<double>& dst = inScratch ? buffer : scratch;
    dst.resize(cols);
    Eigen::Map<Eigen::VectorXd>(dst.data(), Eigen::Index(cols)).noalias() = mat.transpose() * v;
    if (inScratch) std::swap(buffer, scratch);
    else inScratch = true;
    src = scratch.data();
  }
  assert(cols == out.size());
  for (size_t i = 0; i < cols; ++i) out[i] = src[i];
}

} // namespace btfx::compress
