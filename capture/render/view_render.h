#pragma once
// Rendering one camera view of the platform for many lamps: the camera and object do not move while the
// lamps change, so primary rays are traced once per (turntable, camera) and their hit points, normals and
// material values are kept; each lamp then costs one shadow ray and one BRDF evaluation per sample.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "capture/format/rig.h"
#include "capture/render/scene.h"

namespace btfx::capture {

// Antialiasing: pixels on a silhouette or depth edge get kEdgeSamples^2 stratified samples, the others
// one at the pixel centre (interior shading varies slowly at the platform's resolution).
inline constexpr int kEdgeSamples = 4;

struct SurfaceSample {
  Vec3 position;   // object frame, moved off the surface along the geometric normal for shadow rays
  Vec3 geometric;  // geometric normal facing the camera
  Vec3 view;       // unit, toward the camera
  Surface surface; // material at the hit (normal = shading normal)
  float weight;    // fraction of the pixel
};

// The lamp-independent part of one view: per pixel, the backdrop's share and a run of surface samples.
struct ViewSamples {
  int width = 0, height = 0;
  std::vector<Vec3> background;       // per pixel: backdrop radiance x its coverage
  std::vector<uint32_t> first;        // per pixel + 1: samples of pixel i are [first[i], first[i+1])
  std::vector<SurfaceSample> samples;
};

// A pinhole camera (capture-format convention) looking at the object turned by turntableDeg about +Y.
struct ViewCamera {
  Eigen::Matrix3d K;
  Eigen::Matrix4d worldToCamera;
  int width = 0, height = 0;
  double turntableDeg = 0;
};

// Traces the primary rays of one view and evaluates the material at every hit.
ViewSamples traceView(const Scene& scene, const ViewCamera& camera);

// Shades a traced view for one lamp (unit direction toward it, object frame) into linear RGB, 3 floats
// per pixel, row-major; out must hold width * height * 3 floats.
void shadeView(const Scene& scene, const ViewSamples& view, Vec3 lightObject, float* out);

// The backdrop alone as camera sees it (the capture's background image), linear RGB as above.
void renderBackground(const ViewCamera& camera, float* out);

} // namespace btfx::capture
