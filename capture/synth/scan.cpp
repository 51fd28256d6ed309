#include "capture/synth/scan.h"

#include <Eigen/Geometry>

#include "capture/render/camera_encode.h"

namespace btfx::capture {

Mesh simulateScan(const Mesh& mesh, uint64_t seed, Eigen::Matrix4d& scanToObject) {
  uint64_t counter = mixHash(seed ^ 0x5ca9ull);
  auto normal = [&] { return normalFromHash(mixHash(counter++)); };
  // A uniformly random rotation from a normalised 4D Gaussian, a translation of up to about half a radius.
  Eigen::Quaterniond q(normal(), normal(), normal(), normal());
  q.normalize();
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d t(0.3 * normal(), 0.3 * normal(), 0.3 * normal());
  Eigen::Matrix4d objectToScan = Eigen::Matrix4d::Identity();
  objectToScan.topLeftCorner<3, 3>() = R;
  objectToScan.topRightCorner<3, 1>() = t;
  scanToObject = objectToScan.inverse();

  const std::vector<Vec3> normals = vertexNormals(mesh);
  Mesh scan = mesh;
  for (size_t i = 0; i < scan.positions.size(); ++i) {
    const Vec3 p = mesh.positions[i] + normals[i] * float(kScanNoiseSigma * normal());
    const Eigen::Vector3d s = R * Eigen::Vector3d(p.x, p.y, p.z) + t;
    scan.positions[i] = {float(s.x()), float(s.y()), float(s.z())};
  }
  return scan;
}

} // namespace btfx::capture
