#include "acquire/icp.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "acquire/closest_point.h"
#include "acquire/mesh_metrics.h"
#include "base/parallel.h"

namespace btfx::acquire {
namespace {

struct Pca {
  Eigen::Vector3d centroid;
  Eigen::Matrix3d axes; // columns, ascending variance
};

Pca principalAxes(const std::vector<Eigen::Vector3d>& points) {
  Pca out;
  out.centroid.setZero();
  for (const auto& p : points) out.centroid += p;
  out.centroid /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - out.centroid) * (p - out.centroid).transpose();
  out.axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors();
  return out;
}

// The 48 signed permutation matrices; with both PCA frames' handedness folded in, half of them give
// proper rotations.
std::vector<Eigen::Matrix3d> signedPermutations() {
  std::vector<Eigen::Matrix3d> out;
  std::array<int, 3> order{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
      for (int r = 0; r < 3; ++r) s(r, order[size_t(r)]) = (signs >> r) & 1 ? -1 : 1;
      out.push_back(s);
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

struct Matches {
  std::vector<SurfacePoint> nearest;
  std::vector<double> residual;
};

Matches match(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix4d& t, const ClosestPoint& target, int threads) {
  Matches m;
  m.nearest.resize(points.size());
  m.residual.resize(points.size());
  parallelFor(points.size(), threads, [&](size_t i) {
    const Eigen::Vector3d x = t.topLeftCorner<3, 3>() * points[i] + t.topRightCorner<3, 1>();
    m.nearest[i] = target.nearest(x);
    m.residual[i] = m.nearest[i].distance;
  });
  return m;
}

// Tukey's biweight: (1 - (r/c)^2)^2 inside the cut-off, 0 outside (a rejected outlier).
double tukeyWeight(double r, double c) {
  if (r >= c) return 0;
  const double u = r / c;
  return (1 - u * u) * (1 - u * u);
}

// One weighted update, as a rigid transform applied after t. pointToPlane: linearised rotation about the
// weighted centroid (6x6 normal equations); otherwise the weighted Kabsch solution (SVD).
Eigen::Matrix4d update(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix4d& t, const Matches& m,
                       double cut, bool pointToPlane) {
  double wsum = 0;
  Eigen::Vector3d cx = Eigen::Vector3d::Zero(), cy = Eigen::Vector3d::Zero();
  std::vector<double> w(points.size());
  std::vector<Eigen::Vector3d> x(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    x[i] = t.topLeftCorner<3, 3>() * points[i] + t.topRightCorner<3, 1>();
    w[i] = tukeyWeight(m.residual[i], cut);
    wsum += w[i];
    cx += w[i] * x[i];
    cy += w[i] * m.nearest[i].point;
  }
  Eigen::Matrix4d delta = Eigen::Matrix4d::Identity();
  if (!(wsum > 0)) return delta;
  cx /= wsum;
  cy /= wsum;
  if (pointToPlane) {
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    for (size_t i = 0; i < points.size(); ++i) {
      if (w[i] == 0) continue;
      const Eigen::Vector3d& n = m.nearest[i].normal;
      Eigen::Matrix<double, 6, 1> j;
      j << (x[i] - cx).cross(n), n;
      const double e = (x[i] - m.nearest[i].point).dot(n);
      a += w[i] * j * j.transpose();
      b -= w[i] * e * j;
    }
    // A whisper of damping: a surface of revolution leaves its rotation about the axis unconstrained.
    a += Eigen::Matrix<double, 6, 6>::Identity() * (1e-9 * a.trace() / 6 + 1e-300);
    const Eigen::Matrix<double, 6, 1> d = a.ldlt().solve(b);
    const Eigen::Vector3d omega = d.head<3>();
    const double angle = omega.norm();
    const Eigen::Matrix3d r = angle > 0 ? Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    delta.topLeftCorner<3, 3>() = r;
    delta.topRightCorner<3, 1>() = cx - r * cx + d.tail<3>();
  } else {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < points.size(); ++i) h += w[i] * (x[i] - cx) * (m.nearest[i].point - cy).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
    fix(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    const Eigen::Matrix3d r = svd.matrixV() * fix * svd.matrixU().transpose();
    delta.topLeftCorner<3, 3>() = r;
    delta.topRightCorner<3, 1>() = cy - r * cx;
  }
  return delta;
}

struct Run {
  Eigen::Matrix4d transform;
  int iterations = 0;
  bool converged = false;
};

Run iterate(const std::vector<Eigen::Vector3d>& points, Eigen::Matrix4d t, const ClosestPoint& target, double radius,
            double floorSigma, int iterations, bool pointToPlane, const IcpOptions& options, int threads) {
  Run run;
  // How far a rigid change moves points at the target's radius.
  auto moveOf = [radius](const Eigen::Matrix4d& d) {
    return rotationAngleDeg(d.topLeftCorner<3, 3>()) * M_PI / 180 * radius + d.topRightCorner<3, 1>().norm();
  };
  // On a faceted target (a hull from few views) closest points hop between facets and the pose settles
  // into a tiny limit cycle instead of a fixed point: also converged when the net motion over the last
  // kWindow iterations is under kWindow times the tolerance.
  constexpr int kWindow = 5;
  std::vector<Eigen::Matrix4d> history{t};
  for (int it = 0; it < iterations; ++it) {
    const Matches m = match(points, t, target, threads);
    const double sigma = std::max(floorSigma, 1.4826 * median(m.residual));
    const Eigen::Matrix4d delta = update(points, t, m, options.tukey * sigma, pointToPlane);
    t = delta * t;
    history.push_back(t);
    run.iterations = it + 1;
    const bool still = moveOf(delta) < options.tolerance * radius;
    const bool cycling = it + 1 >= kWindow &&
                         moveOf(t * history[history.size() - 1 - kWindow].inverse()) < kWindow * options.tolerance * radius;
    if (still || cycling) {
      run.converged = true;
      break;
    }
  }
  run.transform = t;
  return run;
}

} // namespace

double rotationAngleDeg(const Eigen::Matrix3d& r) {
  const double c = std::clamp((r.trace() - 1) / 2, -1.0, 1.0);
  return std::acos(c) * 180 / M_PI;
}

IcpResult alignPointsToMesh(const std::vector<Eigen::Vector3d>& source, const capture::Mesh& target,
                            const IcpOptions& options) {
  assert(source.size() >= 6 && !target.triangles.empty());
  const ClosestPoint index(target);
  capture::Vec3 centre;
  float radiusF = 0;
  capture::boundingSphere(target, centre, radiusF);
  const double radius = std::max(double(radiusF), 1e-12);
  // Residuals are never trusted below this: float positions and a noise-free scan.
  const double floorSigma = 1e-6 * radius;

  const Pca ps = principalAxes(source);
  const std::vector<Eigen::Vector3d> targetPoints = sampleSurface(target, int(std::max<size_t>(source.size(), 1000)), options.seed + 7);
  const Pca pt = principalAxes(targetPoints);

  std::vector<Eigen::Matrix4d> starts;
  for (const Eigen::Matrix3d& s : signedPermutations()) {
    const Eigen::Matrix3d r = pt.axes * s * ps.axes.transpose();
    if (r.determinant() < 0) continue;
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    t.topLeftCorner<3, 3>() = r;
    t.topRightCorner<3, 1>() = pt.centroid - r * ps.centroid;
    starts.push_back(t);
  }
  std::vector<Eigen::Vector3d> coarse;
  const size_t step = std::max<size_t>(1, source.size() / size_t(std::max(1, options.coarseSamples)));
  for (size_t i = 0; i < source.size(); i += step) coarse.push_back(source[i]);

  std::vector<Run> runs(starts.size());
  std::vector<double> score(starts.size());
  parallelFor(starts.size(), options.threads, [&](size_t k) {
    runs[k] = iterate(coarse, starts[k], index, radius, floorSigma, options.coarseIterations, false, options, 1);
    score[k] = median(match(coarse, runs[k].transform, index, 1).residual);
  });
  const size_t best = size_t(std::min_element(score.begin(), score.end()) - score.begin());

  IcpResult out;
  out.startCandidate = int(best);
  out.startMedian = score[best];
  const Run fine = iterate(source, runs[best].transform, index, radius, floorSigma, options.maxIterations, true, options,
                           options.threads);
  out.transform = fine.transform;
  out.iterations = fine.iterations;
  out.converged = fine.converged;

  const Matches m = match(source, out.transform, index, options.threads);
  out.sigma = std::max(floorSigma, 1.4826 * median(m.residual));
  double sum2 = 0;
  size_t inliers = 0;
  const double band = std::min(options.inlierSigmas * out.sigma, options.inlierBand * radius);
  for (double r : m.residual)
    if (r < band) {
      sum2 += r * r;
      ++inliers;
    }
  out.inlierFraction = double(inliers) / double(source.size());
  out.rmsInliers = inliers ? std::sqrt(sum2 / double(inliers)) : 0;
  return out;
}

} // namespace btfx::acquire
