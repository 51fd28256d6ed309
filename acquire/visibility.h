#pragma once
// Where the mesh is seen from one view (turntable index a, camera b): the object-to-pixel projection and
// a CPU depth raster of the whole mesh, made once per view and shared by all of its lamps, against which
// each texel is depth-tested (a texel hidden by any other part of the object is not visible).
#include <vector>

#include <Eigen/Core>

#include "capture/format/capture_set.h"
#include "capture/geometry/mesh.h"

namespace btfx::acquire {

struct Projected {
  float u = 0, v = 0, depth = 0; // pixel coordinates (pixel centres at integers) and camera-frame z
};

class ViewProjection {
public:
  ViewProjection(const capture::Rig& rig, int a, int b);
  Projected project(capture::Vec3 objectPoint) const;
  capture::Vec3 cameraCentreObject() const { return centre_; }
  int width() const { return width_; }
  int height() const { return height_; }

private:
  Eigen::Matrix3d objectToCamera_;
  Eigen::Vector3d translation_;
  double fx_, fy_, cx_, cy_;
  capture::Vec3 centre_;
  int width_, height_;
};

// Camera-frame depth of the nearest surface at every pixel centre (+inf where the mesh is not seen).
class DepthRaster {
public:
  DepthRaster(const capture::Mesh& mesh, const ViewProjection& view);
  // Whether a point at depth z projecting to (u, v) is not behind the surface: z within the relative
  // tolerance of the farthest finite raster depth at the four pixel centres around (u, v). Occlusion is
  // thus decided to within a pixel; a point whose four pixels all miss the mesh is not visible.
  bool visible(const Projected& p, float relativeTolerance) const;
  float at(int x, int y) const { return depth_[size_t(y) * size_t(width_) + size_t(x)]; }

private:
  int width_, height_;
  std::vector<float> depth_;
};

} // namespace btfx::acquire
