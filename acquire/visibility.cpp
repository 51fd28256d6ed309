#include "acquire/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace btfx::acquire {

ViewProjection::ViewProjection(const capture::Rig& rig, int a, int b) {
  const capture::RigCamera& cam = rig.cameras[size_t(b)];
  const Eigen::Matrix3d R = cam.worldToCamera.topLeftCorner<3, 3>();
  translation_ = cam.worldToCamera.topRightCorner<3, 1>();
  objectToCamera_ = R * capture::rotationY(a * rig.turntableStepDeg);
  fx_ = cam.K(0, 0);
  fy_ = cam.K(1, 1);
  cx_ = cam.K(0, 2);
  cy_ = cam.K(1, 2);
  const Eigen::Vector3d c = -objectToCamera_.transpose() * translation_;
  centre_ = {float(c.x()), float(c.y()), float(c.z())};
  width_ = rig.width;
  height_ = rig.height;
}

Projected ViewProjection::project(capture::Vec3 p) const {
  const Eigen::Vector3d x = objectToCamera_ * Eigen::Vector3d(p.x, p.y, p.z) + translation_;
  return {float(fx_ * x.x() / x.z() + cx_), float(fy_ * x.y() / x.z() + cy_), float(x.z())};
}

DepthRaster::DepthRaster(const capture::Mesh& mesh, const ViewProjection& view)
    : width_(view.width()), height_(view.height()),
      depth_(size_t(view.width()) * size_t(view.height()), std::numeric_limits<float>::infinity()) {
  std::vector<Projected> pv(mesh.positions.size());
  for (size_t i = 0; i < pv.size(); ++i) pv[i] = view.project(mesh.positions[i]);
  for (const auto& t : mesh.triangles) {
    const Projected &p0 = pv[t[0]], &p1 = pv[t[1]], &p2 = pv[t[2]];
    // The rig's cameras are outside the object; a triangle reaching behind the camera is not rasterised.
    if (p0.depth <= 0 || p1.depth <= 0 || p2.depth <= 0) continue;
    const double area = double(p1.u - p0.u) * (p2.v - p0.v) - double(p2.u - p0.u) * (p1.v - p0.v);
    if (area == 0) continue; // both orientations are rasterised: depth, not facing, is decided here
    const int x0 = std::max(0, int(std::ceil(std::min({p0.u, p1.u, p2.u}))));
    const int x1 = std::min(width_ - 1, int(std::floor(std::max({p0.u, p1.u, p2.u}))));
    const int y0 = std::max(0, int(std::ceil(std::min({p0.v, p1.v, p2.v}))));
    const int y1 = std::min(height_ - 1, int(std::floor(std::max({p0.v, p1.v, p2.v}))));
    const double inv0 = 1.0 / p0.depth, inv1 = 1.0 / p1.depth, inv2 = 1.0 / p2.depth;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double w1 = (double(x - p0.u) * (p2.v - p0.v) - double(p2.u - p0.u) * (y - p0.v)) / area;
        const double w2 = (double(p1.u - p0.u) * (y - p0.v) - double(x - p0.u) * (p1.v - p0.v)) / area;
        const double w0 = 1 - w1 - w2;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        // 1/z is affine in screen space: the perspective-correct depth.
        const float z = float(1.0 / (w0 * inv0 + w1 * inv1 + w2 * inv2));
        float& d = depth_[size_t(y) * size_t(width_) + size_t(x)];
        d = std::min(d, z);
      }
  }
}

bool DepthRaster::visible(const Projected& p, float relativeTolerance) const {
  // The farthest depth of the four pixel centres around (u, v): a texel on an oblique surface is compared
  // with the surface around it (not just the nearest centre, which may be a neighbour triangle's), and a
  // texel on its own silhouette edge counts as seen where any neighbour pixel shows the mesh.
  const int x0 = int(std::floor(p.u)), y0 = int(std::floor(p.v));
  float farthest = -std::numeric_limits<float>::infinity();
  for (int y = y0; y <= y0 + 1; ++y)
    for (int x = x0; x <= x0 + 1; ++x)
      if (x >= 0 && y >= 0 && x < width_ && y < height_ && std::isfinite(at(x, y))) farthest = std::max(farthest, at(x, y));
  return std::isfinite(farthest) && p.depth <= farthest * (1 + relativeTolerance);
}

} // namespace btfx::acquire
