// The platform's renderer: energy conservation, watertight tracing, and that the renderer draws known
// 3D points where the rig's cameras project them.
#include <doctest/doctest.h>

#include <cmath>

#include "capture/format/rig.h"
#include "capture/render/brdf.h"
#include "capture/render/camera_encode.h"
#include "capture/render/scene.h"
#include "capture/render/view_render.h"

using namespace btfx::capture;

namespace {

// A closed UV sphere.
Mesh uvSphere(Vec3 c, float r, int rings, int segments) {
  Mesh m;
  m.positions.push_back(c + Vec3{0, -r, 0});
  for (int i = 1; i < rings; ++i) {
    const float phi = -1.5707963f + 3.14159265f * float(i) / float(rings);
    for (int j = 0; j < segments; ++j) {
      const float theta = 6.2831853f * float(j) / float(segments);
      m.positions.push_back(c + Vec3{r * std::cos(phi) * std::sin(theta), r * std::sin(phi), r * std::cos(phi) * std::cos(theta)});
    }
  }
  m.positions.push_back(c + Vec3{0, r, 0});
  const uint32_t top = uint32_t(m.positions.size() - 1), k = uint32_t(segments);
  auto at = [&](int ring, uint32_t j) { return 1 + uint32_t(ring) * k + j % k; };
  for (uint32_t j = 0; j < k; ++j) m.triangles.push_back({0, at(0, j + 1), at(0, j)});
  for (int i = 0; i + 2 < rings; ++i)
    for (uint32_t j = 0; j < k; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (uint32_t j = 0; j < k; ++j) m.triangles.push_back({top, at(rings - 2, j), at(rings - 2, j + 1)});
  return m;
}

class White final : public Material {
public:
  Surface at(Vec3, Vec3 n) const override {
    Surface s;
    s.albedo = {0.8f, 0.8f, 0.8f};
    s.normal = n;
    return s;
  }
  nlohmann::json describe() const override { return {}; }
};

} // namespace

TEST_CASE("the BRDF reflects at most the energy it receives") {
  // Directional albedo: integral over the hemisphere of BRDF x cos, for light from v (reciprocity).
  const Vec3 n{0, 0, 1};
  Surface s;
  s.albedo = {1, 1, 1};
  s.normal = n;
  for (float f0 : {0.0f, 0.04f, 0.9f})
    for (float alpha : {0.02f, 0.2f, 0.8f, 1.0f})
      for (float sheen : {0.0f, 1.0f})
        for (float thetaV : {0.0f, 0.7f, 1.3f, 1.5f}) {
          s.f0 = f0;
          s.alpha = alpha;
          s.sheen = sheen;
          const Vec3 v{std::sin(thetaV), 0, std::cos(thetaV)};
          // Midpoint rule in (cos theta, phi): dw = d(cos theta) d(phi); fine enough for rough lobes,
          // and the narrow lobes are bounded well below one.
          constexpr int kN = 256;
          double sum = 0;
          for (int i = 0; i < kN; ++i)
            for (int j = 0; j < kN; ++j) {
              const float ct = (float(i) + 0.5f) / kN, st = std::sqrt(1 - ct * ct);
              const float phi = 6.2831853f * (float(j) + 0.5f) / kN;
              const Vec3 l{st * std::cos(phi), st * std::sin(phi), ct};
              sum += double(reflectedCosine(s, n, v, l).x) * (1.0 / kN) * (6.2831853 / kN);
            }
          CAPTURE(f0);
          CAPTURE(alpha);
          CAPTURE(sheen);
          CAPTURE(thetaV);
          // alpha = 0.02 is too narrow for the grid: its integral is checked for not blowing up only.
          CHECK(sum <= (alpha < 0.05f ? 1.2 : 1.0));
          if (alpha > 0.1f && f0 < 0.5f && thetaV < 1.0f) CHECK(sum > 0.7); // and it is not far below
        }
}

TEST_CASE("rays never slip between the triangles of a closed mesh") {
  const Mesh sphere = uvSphere({0, 0, 0}, 1.0f, 24, 48);
  const Bvh bvh(sphere);
  int misses = 0;
  // Rays from outside aimed at vertices and edge midpoints, where a non-watertight test leaks.
  for (size_t i = 0; i < sphere.triangles.size(); ++i) {
    const auto& t = sphere.triangles[i];
    const Vec3 targets[2] = {sphere.positions[t[0]], (sphere.positions[t[0]] + sphere.positions[t[1]]) * 0.5f};
    for (const Vec3& target : targets) {
      const Vec3 origin = target * 3.0f + Vec3{0.01f, 0.02f, 0.0f};
      Hit h;
      if (!bvh.closest({origin, target * 0.5f - origin}, 0, 1e30f, h)) ++misses;
    }
  }
  CHECK(misses == 0);
  Hit h;
  REQUIRE(bvh.closest({{0, 0, 5}, {0, 0, -1}}, 0, 1e30f, h));
  CHECK(h.t == doctest::Approx(4.0).epsilon(0.01));
  CHECK(bvh.occluded({{0, 0, 5}, {0, 0, -1}}, 0, 10));
  CHECK_FALSE(bvh.occluded({{0, 0, 5}, {0, 0, 1}}, 0, 10));
}

TEST_CASE("known 3D points are drawn within 0.5 px of where the rig's cameras project them") {
  // Small white spheres at known object-frame points, photographed by the small rig's cameras at every
  // turntable index: the centroid of each sphere's pixels is its centre's projection.
  const std::vector<Vec3> points = {{0.5f, 0.3f, 0.2f}, {-0.4f, -0.2f, 0.45f}, {0.1f, 0.6f, -0.5f}};
  constexpr float kRadius = 0.03f;
  Object o;
  o.name = "markers";
  for (const Vec3& p : points) {
    const Mesh s = uvSphere(p, kRadius, 12, 24);
    const uint32_t base = uint32_t(o.mesh.positions.size());
    o.mesh.positions.insert(o.mesh.positions.end(), s.positions.begin(), s.positions.end());
    for (auto t : s.triangles) o.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  o.material = std::make_shared<White>();
  const Scene scene(std::move(o), Lighting{2.5f, 1.0f}); // full ambient: every pixel of a sphere is bright
  const Rig rig = smallRig(160, 120);
  int checked = 0;
  for (int a = 0; a < rig.turntableCount; ++a)
    for (int b = 0; b < int(rig.cameras.size()); ++b) {
      const RigCamera& c = rig.cameras[size_t(b)];
      const ViewCamera camera{c.K, c.worldToCamera, rig.width, rig.height, a * rig.turntableStepDeg};
      std::vector<float> image(size_t(rig.width * rig.height * 3)), background(image.size());
      shadeView(scene, traceView(scene, camera), {0, 1, 0}, image.data());
      renderBackground(camera, background.data());
      for (const Vec3& p : points) {
        // Projection by the format's rules: object turned by a x step about +Y, then K [R | t].
        const Eigen::Vector3d world = rotationY(a * rig.turntableStepDeg) * Eigen::Vector3d(p.x, p.y, p.z);
        const Eigen::Vector3d cam = c.worldToCamera.topLeftCorner<3, 3>() * world + c.worldToCamera.topRightCorner<3, 1>();
        const Eigen::Vector3d uv = c.K * (cam / cam.z());
        // Another marker projecting close by would mix into the centroid: skip that one.
        bool crowded = false;
        for (const Vec3& q : points) {
          if (&q == &p) continue;
          const Eigen::Vector3d wq = rotationY(a * rig.turntableStepDeg) * Eigen::Vector3d(q.x, q.y, q.z);
          const Eigen::Vector3d cq = c.worldToCamera.topLeftCorner<3, 3>() * wq + c.worldToCamera.topRightCorner<3, 1>();
          const Eigen::Vector3d uq = c.K * (cq / cq.z());
          crowded |= (uq - uv).head<2>().norm() < 20;
        }
        if (crowded) continue;
        // Centroid of the sphere's coverage within a window around the expected spot.
        double sx = 0, sy = 0, sw = 0;
        for (int y = int(uv.y()) - 8; y <= int(uv.y()) + 8; ++y)
          for (int x = int(uv.x()) - 8; x <= int(uv.x()) + 8; ++x) {
            if (x < 0 || y < 0 || x >= rig.width || y >= rig.height) continue;
            const size_t i = size_t(y * rig.width + x) * 3;
            // Coverage from the difference to the backdrop (sphere radiance 0.8, backdrop ~0.05).
            const double w = std::clamp(double(image[i + 1] - background[i + 1]) / (0.8 - double(background[i + 1])), 0.0, 1.0);
            sx += w * x;
            sy += w * y;
            sw += w;
          }
        REQUIRE(sw > 3); // drawn, and near where it should be
        CAPTURE(a);
        CAPTURE(b);
        CHECK(std::abs(sx / sw - uv.x()) < 0.5);
        CHECK(std::abs(sy / sw - uv.y()) < 0.5);
        ++checked;
      }
    }
  CHECK(checked >= 4 * 2 * 3 - 4);
}

TEST_CASE("camera encoding: sRGB, clipping, seeded noise") {
  const float linear[6] = {0.0f, 0.2141f, 1.0f, 2.0f, -1.0f, 0.5f};
  const cv::Mat clean = encodeSrgb8(linear, 2, 1, 0, 1, 7);
  const cv::Vec3b p0 = clean.at<cv::Vec3b>(0, 0), p1 = clean.at<cv::Vec3b>(0, 1);
  CHECK(int(p0[2]) == 0);   // R of pixel 0 (OpenCV stores B, G, R)
  CHECK(int(p0[1]) == 128); // linear 0.214 is sRGB 0.5
  CHECK(int(p0[0]) == 255);
  CHECK(int(p1[2]) == 255); // clipped
  CHECK(int(p1[1]) == 0);
  CHECK(int(p1[0]) == 188);
  std::vector<float> grey(64 * 64 * 3, 0.2140f);
  const cv::Mat a = encodeSrgb8(grey.data(), 64, 64, 2, 5, 1), b = encodeSrgb8(grey.data(), 64, 64, 2, 5, 1);
  const cv::Mat c = encodeSrgb8(grey.data(), 64, 64, 2, 6, 1);
  CHECK(cv::norm(a, b, cv::NORM_INF) == 0);
  CHECK(cv::norm(a, c, cv::NORM_INF) > 0);
  cv::Scalar mean, stddev;
  cv::meanStdDev(a, mean, stddev);
  CHECK(mean[1] == doctest::Approx(128).epsilon(0.01));
  CHECK(stddev[1] == doctest::Approx(2.0).epsilon(0.1));
}
