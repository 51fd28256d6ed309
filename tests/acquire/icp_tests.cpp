// Robust ICP: a known rigid motion (a large rotation, so the principal-axis start matters) is recovered
// from noisy surface points of which 20% are outliers, and the report says how well it fits.
#include <doctest/doctest.h>

#include <random>

#include <Eigen/Geometry>

#include "acquire/icp.h"
#include "acquire/mesh_metrics.h"
#include "capture/geometry/polygonize.h"

using namespace btfx;
using namespace btfx::acquire;

namespace {

// An asymmetric body (no rotation maps it onto itself): an ellipsoid with a ball on one side and a
// smaller one on another.
capture::Mesh lumpyBody() {
  auto sdf = [](capture::Vec3 p) {
    const capture::Vec3 q{p.x / 1.0f, p.y / 0.6f, p.z / 0.45f};
    const float ellipsoid = (capture::length(q) - 1) * 0.45f;
    const float ball = capture::length(p - capture::Vec3{0.55f, 0.35f, 0.1f}) - 0.3f;
    const float bead = capture::length(p - capture::Vec3{-0.5f, -0.1f, 0.3f}) - 0.18f;
    return std::min(ellipsoid, std::min(ball, bead));
  };
  return capture::polygonize(sdf, {-1.2f, -1.0f, -0.8f}, {1.2f, 1.0f, 0.8f}, 0.045f);
}

} // namespace

TEST_CASE("ICP recovers a known rigid transform under noise with 20% outliers") {
  const capture::Mesh target = lumpyBody();
  // Truth: source (scan frame) to target (object frame).
  Eigen::Matrix4d truth = Eigen::Matrix4d::Identity();
  truth.topLeftCorner<3, 3>() = Eigen::AngleAxisd(137 * M_PI / 180, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  truth.topRightCorner<3, 1>() = Eigen::Vector3d(0.7, -1.3, 2.1);
  const Eigen::Matrix4d inverse = truth.inverse();

  const double noise = 0.003; // per axis, target units (the body's radius is about 1.1)
  std::mt19937_64 random(42);
  std::normal_distribution<double> gauss(0, noise);
  std::vector<Eigen::Vector3d> source = sampleSurface(target, 2500, 9);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (Eigen::Vector3d& p : source) {
    p += Eigen::Vector3d(gauss(random), gauss(random), gauss(random));
    p = inverse.topLeftCorner<3, 3>() * p + inverse.topRightCorner<3, 1>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Every fifth point becomes an outlier anywhere in the scan's bounding box widened by 20%.
  std::uniform_real_distribution<double> unit(0, 1);
  const Eigen::Vector3d span = hi - lo;
  for (size_t i = 0; i < source.size(); i += 5)
    source[i] = lo - 0.1 * span + Eigen::Vector3d(unit(random), unit(random), unit(random)).cwiseProduct(1.2 * span);

  IcpOptions options;
  options.samples = int(source.size());
  const IcpResult r = alignPointsToMesh(source, target, options);
  const double rotationError = rotationAngleDeg(r.transform.topLeftCorner<3, 3>() * truth.topLeftCorner<3, 3>().transpose());
  // Translation error measured where it matters, at the object: the moved centroid of the true points.
  const double translationError = (r.transform.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm();
  MESSAGE("rotation error " << rotationError << " deg, translation error " << translationError << ", inliers "
                            << r.inlierFraction << ", RMS " << r.rmsInliers << ", iterations " << r.iterations);
  // Tolerances: 0.2 degree and 0.005 units (0.5% of the radius) for 0.003 noise on 2000 inliers.
  CHECK(rotationError < 0.2);
  CHECK(translationError < 0.005);
  CHECK(r.converged);
  CHECK(r.iterations < options.maxIterations);
  // About 80% inliers: the outliers that happen to fall within the inlier band of the surface count too.
  CHECK(r.inlierFraction > 0.75);
  CHECK(r.inlierFraction < 0.86);
  // Residual of a point to the surface is its noise along the normal: about `noise`.
  CHECK(r.rmsInliers < 1.5 * noise);
  CHECK(r.rmsInliers > 0.5 * noise);
}

TEST_CASE("ICP reports no convergence when given no iterations to converge in") {
  const capture::Mesh target = lumpyBody();
  std::vector<Eigen::Vector3d> source = sampleSurface(target, 500, 2);
  for (Eigen::Vector3d& p : source) p = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) * p + Eigen::Vector3d(0.05, 0, 0);
  IcpOptions options;
  options.maxIterations = 1;
  options.coarseIterations = 1;
  const IcpResult r = alignPointsToMesh(source, target, options);
  CHECK_FALSE(r.converged);
  CHECK(r.iterations == 1);
}
