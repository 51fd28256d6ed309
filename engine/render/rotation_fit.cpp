#include "engine/render/rotation_fit.h"

#include <cassert>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace btfx::engine {

RotationFit fitRotation(std::span<const glm::dvec3> before, std::span<const glm::dvec3> after) {
  assert(before.size() == after.size());
  // Shorter than this a direction is noise: a collapsed edge.
  constexpr double kDegenerate = 1e-12;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  RotationFit fit;
  for (size_t i = 0; i < before.size(); ++i) {
    const double la = glm::length(before[i]), lb = glm::length(after[i]);
    if (!(la > kDegenerate && lb > kDegenerate)) continue;
    const glm::dvec3 a = before[i] / la, b = after[i] / lb;
    h += Eigen::Vector3d(a.x, a.y, a.z) * Eigen::Vector3d(b.x, b.y, b.z).transpose();
    ++fit.pairsUsed;
  }
  if (fit.pairsUsed == 0) {
    fit.determined = false;
    return fit;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d v = svd.matrixV();
  const Eigen::Matrix3d u = svd.matrixU();
  // Fewer than two independent directions leave a free rotation about them.
  fit.determined = svd.singularValues()(1) > 1e-9 * svd.singularValues()(0);
  if ((v * u.transpose()).determinant() < 0) v.col(2) = -v.col(2); // a reflection: flip the weakest axis
  const Eigen::Matrix3d r = v * u.transpose();
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) fit.rotation[c][row] = r(row, c); // glm is column-major
  return fit;
}

} // namespace btfx::engine
