#pragma once
// Registering a range scan onto the carved hull (paper section 3, after Wheeler and Ikeuchi 1995's robust
// ICP): a global start from centroids and principal axes, trying each of the 24 axis assignments a PCA
// cannot tell apart (sign and order of the axes) with a short point-to-point ICP, then point-to-plane ICP
// whose residuals are weighted by Tukey's biweight M-estimator, the scale re-estimated every iteration from
// the median residual, so that outliers (the hull's bridges over concavities, scanner spikes) get weight 0.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "capture/geometry/mesh.h"
#include "base/error.h"

namespace btfx::acquire {

struct IcpOptions {
  int samples = 6000;           // scan surface points used (area-uniform)
  int maxIterations = 100;      // the fine stage
  int coarseSamples = 600;      // per start candidate
  int coarseIterations = 12;
  double tolerance = 1e-5;      // converged when an update moves points less than this x target radius
                                // (or five updates together less than five times that: a limit cycle)
  double tukey = 4.685;         // biweight cut-off in robust sigmas (95% efficiency under Gaussian noise)
  double inlierSigmas = 3;      // residuals below this many robust sigmas count as inliers in the report,
  double inlierBand = 0.05;     // but never beyond this x target radius (when most points are far, sigma is)
  uint64_t seed = 1;
  int threads = 0;
};

struct IcpResult {
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity(); // source (scan) to target (hull) frame
  double rmsInliers = 0;      // RMS residual of the inliers, target units
  double inlierFraction = 0;  // of the source points
  double sigma = 0;           // final robust scale (1.4826 x median residual)
  int iterations = 0;         // fine-stage iterations run
  bool converged = false;     // the pose stopped moving (see tolerance) before maxIterations
  int startCandidate = -1;    // which of the 24 principal-axis starts won
  double startMedian = 0;     // its median residual after the coarse stage
};

// Aligns source points to target's surface. Needs at least 6 points and a target with triangles of
// non-zero area (assert). Deterministic for a seed, independent of threads.
IcpResult alignPointsToMesh(const std::vector<Eigen::Vector3d>& source, const capture::Mesh& target,
                            const IcpOptions& options);

// Rotation angle of R in degrees (0 for the identity).
double rotationAngleDeg(const Eigen::Matrix3d& r);

} // namespace btfx::acquire
