#include "compress/factored_dc.h"

#include <Eigen/SVD>

namespace btfx::compress {

QuantizedDc factorDc(const std::vector<double>& dc, size_t views, size_t lights, size_t texels, double budgetSquared) {
  QuantizedDc dense = quantizeDc(dc);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> d(
      dc.data(), Eigen::Index(views), Eigen::Index(lights));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(d, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Expansion e({views, lights});
  std::vector<std::vector<double>> vectors(2);
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) {
    const Eigen::VectorXd u = svd.matrixU().col(k), v = svd.matrixV().col(k);
    vectors[0].assign(u.data(), u.data() + u.size());
    vectors[1].assign(v.data(), v.data() + v.size());
    e.append(svd.singularValues()(k), vectors);
    QuantizedDc f;
    f.factors = quantize(e);
    if (format::dcBytes(f) >= format::dcBytes(dense)) break;
    format::expandDc(f);
    const std::vector<double> stored = dequantizeDc(f);
    double error = 0;
    for (size_t i = 0; i < dc.size(); ++i) error += (dc[i] - stored[i]) * (dc[i] - stored[i]);
    if (double(texels) * error <= budgetSquared) return f;
  }
  return dense;
}

} // namespace btfx::compress
