#include "acquire/texture_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "capture/render/camera_encode.h"
#include "image/srgb.h"

namespace btfx::acquire {

capture::Vec3 texelPoint(const capture::Mesh& mesh, size_t triangle, TexelCoord s) {
  const auto& t = mesh.triangles[triangle];
  const capture::Vec3 v0 = mesh.positions[t[0]], v1 = mesh.positions[t[1]], v2 = mesh.positions[t[2]];
  return v0 * (1 - s.s0 - s.s1) + v1 * s.s0 + v2 * s.s1;
}

std::vector<capture::Vec3> triangleNormals(const capture::Mesh& mesh) {
  std::vector<capture::Vec3> out(mesh.triangles.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const capture::Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    out[i] = capture::normalize(capture::cross(b - a, c - a));
  }
  return out;
}

namespace {

// Inside where any of the four pixels around (u, v) is (the same one-pixel reach as the depth test).
bool insideSilhouette(const cv::Mat1b& mask, float u, float v) {
  const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
  for (int y = y0; y <= y0 + 1; ++y)
    for (int x = x0; x <= x0 + 1; ++x)
      if (x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask(y, x)) return true;
  return false;
}

} // namespace

ViewTexels viewTexels(const capture::Mesh& mesh, const std::vector<capture::Vec3>& normals,
                      const std::vector<TexelCoord>& lattice, const ViewProjection& view, const DepthRaster& depth,
                      const cv::Mat1b& silhouette, const BoundaryMatte* matte, size_t first, size_t count,
                      const SamplingOptions& options) {
  ViewTexels vt;
  vt.first = first;
  vt.count = count;
  vt.texels = lattice.size();
  vt.at.resize(count * vt.texels);
  vt.usable.assign(count, 0);
  vt.boundary.assign(count, 0);
  vt.mixed.assign(count * vt.texels, 0);
  const float cosBoundary = float(std::cos(options.boundaryDeg * M_PI / 180.0));
  const capture::Vec3 eye = view.cameraCentreObject();
  const int w = view.width(), h = view.height();
  for (size_t k = 0; k < count; ++k) {
    const size_t p = first + k;
    const auto& tri = mesh.triangles[p];
    const capture::Vec3 centroid = (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0f;
    const float cosView = capture::dot(normals[p], capture::normalize(eye - centroid));
    if (!(cosView > 0)) continue;
    const bool boundary = cosView < cosBoundary && matte != nullptr;
    vt.boundary[k] = boundary ? 1 : 0;
    size_t seen = 0;
    for (size_t t = 0; t < vt.texels; ++t) {
      const Projected q = view.project(texelPoint(mesh, p, lattice[t]));
      vt.at[k * vt.texels + t] = q;
      // Bilinear sampling needs the four pixels around (u, v) inside the image.
      if (!(q.u >= 0 && q.v >= 0 && q.u <= float(w - 1) && q.v <= float(h - 1))) continue;
      if (!depth.visible(q, options.depthTolerance)) continue;
      const bool inside = insideSilhouette(silhouette, q.u, q.v);
      const bool band = boundary && matte->inBand(q.u, q.v);
      if (!inside && !band) continue;
      if (band) vt.mixed[k * vt.texels + t] = 1;
      ++seen;
    }
    if (seen == vt.texels) vt.usable[k] = 1;
    else if (seen > 0) ++vt.partial;
  }
  return vt;
}

cv::Vec3f bilinear(const cv::Mat& image, float u, float v) {
  const int w = image.cols, h = image.rows;
  u = std::clamp(u, 0.0f, float(w - 1));
  v = std::clamp(v, 0.0f, float(h - 1));
  const int x0 = std::min(int(u), w - 2 < 0 ? 0 : w - 2), y0 = std::min(int(v), h - 2 < 0 ? 0 : h - 2);
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const float fx = u - float(x0), fy = v - float(y0);
  const cv::Vec3f* r0 = image.ptr<cv::Vec3f>(y0);
  const cv::Vec3f* r1 = image.ptr<cv::Vec3f>(y1);
  return (r0[x0] * (1 - fx) + r0[x1] * fx) * (1 - fy) + (r1[x0] * (1 - fx) + r1[x1] * fx) * fy;
}

namespace {
constexpr int kLutSize = 4096; // linear steps of 1/4096: the curve's interpolation error is under 0.01 codes
struct CodeLut {
  std::array<float, kLutSize + 1> code;
  CodeLut() {
    for (int i = 0; i <= kLutSize; ++i) code[size_t(i)] = 255.0f * image::linearToSrgb(float(i) / kLutSize);
  }
};
} // namespace

float linearToCode(float linear) {
  static const CodeLut lut;
  if (!(linear > 0)) return 0;
  if (linear >= 1) return 255;
  const float x = linear * kLutSize;
  const int i = int(x);
  const float f = x - float(i);
  return lut.code[size_t(i)] * (1 - f) + lut.code[size_t(i) + 1] * f;
}

} // namespace btfx::acquire
