#include "capture/render/view_render.h"

#include <cmath>

#include <Eigen/Geometry>

#include "capture/render/brdf.h"

namespace btfx::capture {
namespace {

// Shadow rays start this far off the surface (object units, object radius ~1): above float error of
// the hit point, below any feature of the built-in objects.
constexpr float kShadowOffset = 2e-4f;

struct CameraRays {
  Vec3 originObject;
  Eigen::Matrix3d pixelToObject; // (u, v, 1) to an object-frame direction
  Eigen::Matrix3d objectToWorld;

  Ray ray(double u, double v) const {
    const Eigen::Vector3d d = pixelToObject * Eigen::Vector3d(u, v, 1);
    return {originObject, Vec3{float(d.x()), float(d.y()), float(d.z())}};
  }
  Vec3 worldDirection(const Ray& r) const {
    const Eigen::Vector3d d = objectToWorld * Eigen::Vector3d(r.direction.x, r.direction.y, r.direction.z);
    return normalize(Vec3{float(d.x()), float(d.y()), float(d.z())});
  }
};

CameraRays cameraRays(const ViewCamera& c) {
  const Eigen::Matrix3d R = c.worldToCamera.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = c.worldToCamera.topRightCorner<3, 1>();
  const Eigen::Matrix3d worldToObject = rotationY(-c.turntableDeg);
  const Eigen::Vector3d centre = worldToObject * (-R.transpose() * t);
  CameraRays rays;
  rays.originObject = {float(centre.x()), float(centre.y()), float(centre.z())};
  rays.pixelToObject = worldToObject * R.transpose() * c.K.inverse();
  rays.objectToWorld = worldToObject.transpose();
  return rays;
}

struct PrimarySample {
  bool hit = false;
  Hit h;
  Ray ray;
};

SurfaceSample surfaceSample(const Scene& scene, const PrimarySample& p, float weight) {
  SurfaceSample s;
  const Vec3 hitPoint = p.ray.origin + p.ray.direction * p.h.t;
  s.view = normalize(-p.ray.direction);
  s.geometric = scene.geometricNormal(p.h.triangle);
  if (dot(s.geometric, s.view) < 0) s.geometric = -s.geometric;
  Vec3 n = scene.shadingNormal(p.h);
  if (dot(n, s.view) < 0) n = normalize(n - s.view * (1.01f * dot(n, s.view))); // never face away from the camera
  s.surface = scene.object().material->at(hitPoint, n);
  s.position = hitPoint + s.geometric * kShadowOffset;
  s.weight = weight;
  return s;
}

PrimarySample tracePrimary(const Scene& scene, const CameraRays& rays, double u, double v) {
  PrimarySample p;
  p.ray = rays.ray(u, v);
  p.hit = scene.bvh().closest(p.ray, 0.0f, 1e30f, p.h);
  return p;
}

} // namespace

ViewSamples traceView(const Scene& scene, const ViewCamera& camera) {
  const CameraRays rays = cameraRays(camera);
  const int w = camera.width, h = camera.height;
  std::vector<PrimarySample> centre(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) centre[size_t(y) * size_t(w) + size_t(x)] = tracePrimary(scene, rays, x, y);

  // An edge pixel: a 4-neighbour differs in coverage or lies at a clearly different depth.
  auto edge = [&](int x, int y) {
    const PrimarySample& c = centre[size_t(y) * size_t(w) + size_t(x)];
    const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
    for (int i = 0; i < 4; ++i) {
      if (nx[i] < 0 || ny[i] < 0 || nx[i] >= w || ny[i] >= h) continue;
      const PrimarySample& o = centre[size_t(ny[i]) * size_t(w) + size_t(nx[i])];
      if (o.hit != c.hit) return true;
      if (c.hit && std::abs(o.h.t - c.h.t) > 0.02f * c.h.t) return true;
    }
    return false;
  };

  ViewSamples view;
  view.width = w;
  view.height = h;
  view.background.resize(size_t(w) * size_t(h));
  view.first.resize(size_t(w) * size_t(h) + 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      view.first[i] = uint32_t(view.samples.size());
      view.background[i] = {0, 0, 0};
      if (!edge(x, y)) {
        if (centre[i].hit) view.samples.push_back(surfaceSample(scene, centre[i], 1.0f));
        else view.background[i] = backdropRadiance(rays.worldDirection(centre[i].ray));
        continue;
      }
      constexpr float kWeight = 1.0f / float(kEdgeSamples * kEdgeSamples);
      for (int sy = 0; sy < kEdgeSamples; ++sy)
        for (int sx = 0; sx < kEdgeSamples; ++sx) {
          const double u = x + (sx + 0.5) / kEdgeSamples - 0.5, v = y + (sy + 0.5) / kEdgeSamples - 0.5;
          const PrimarySample p = tracePrimary(scene, rays, u, v);
          if (p.hit) view.samples.push_back(surfaceSample(scene, p, kWeight));
          else view.background[i] += backdropRadiance(rays.worldDirection(p.ray)) * kWeight;
        }
    }
  view.first.back() = uint32_t(view.samples.size());
  return view;
}

void shadeView(const Scene& scene, const ViewSamples& view, Vec3 light, float* out) {
  const Lighting& lighting = scene.lighting();
  const size_t n = size_t(view.width) * size_t(view.height);
  for (size_t i = 0; i < n; ++i) {
    Vec3 c = view.background[i];
    for (uint32_t k = view.first[i]; k < view.first[i + 1]; ++k) {
      const SurfaceSample& s = view.samples[k];
      Vec3 radiance = s.surface.albedo * lighting.ambient;
      // A lamp below the shading or the geometric horizon lights nothing: no shadow ray needed.
      if (dot(s.surface.normal, light) > 0 && dot(s.geometric, light) > -0.2f &&
          !scene.bvh().occluded({s.position, light}, 0.0f, 1e30f))
        radiance += reflectedCosine(s.surface, s.surface.normal, s.view, light) * lighting.lampIrradiance;
      c += radiance * s.weight;
    }
    out[3 * i] = c.x;
    out[3 * i + 1] = c.y;
    out[3 * i + 2] = c.z;
  }
}

void renderBackground(const ViewCamera& camera, float* out) {
  const CameraRays rays = cameraRays(camera);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const Vec3 c = backdropRadiance(rays.worldDirection(rays.ray(x, y)));
      const size_t i = size_t(y) * size_t(camera.width) + size_t(x);
      out[3 * i] = c.x;
      out[3 * i + 1] = c.y;
      out[3 * i + 2] = c.z;
    }
}

} // namespace btfx::capture
