#include "capture/objects/pattern.h"
#include "image/srgb.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace btfx::capture {
namespace {

uint32_t hash3(int x, int y, int z) {
  uint32_t h = uint32_t(x) * 0x8da6b343u ^ uint32_t(y) * 0xd8163841u ^ uint32_t(z) * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

float lattice(int x, int y, int z) { return float(hash3(x, y, z) >> 8) * (1.0f / 16777216.0f); }

float smooth(float t) { return t * t * (3 - 2 * t); }

} // namespace

float valueNoise(Vec3 p) {
  const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const int x = int(fx), y = int(fy), z = int(fz);
  const float tx = smooth(p.x - fx), ty = smooth(p.y - fy), tz = smooth(p.z - fz);
  auto l = [](float a, float b, float t) { return a + (b - a) * t; };
  const float c00 = l(lattice(x, y, z), lattice(x + 1, y, z), tx);
  const float c10 = l(lattice(x, y + 1, z), lattice(x + 1, y + 1, z), tx);
  const float c01 = l(lattice(x, y, z + 1), lattice(x + 1, y, z + 1), tx);
  const float c11 = l(lattice(x, y + 1, z + 1), lattice(x + 1, y + 1, z + 1), tx);
  return l(l(c00, c10, ty), l(c01, c11, ty), tz);
}

float fractalNoise(Vec3 p, int octaves) {
  float sum = 0, weight = 0, amplitude = 1;
  for (int i = 0; i < octaves; ++i) {
    sum += amplitude * valueNoise(p);
    weight += amplitude;
    amplitude *= 0.5f;
    p = p * 2.03f + Vec3{17.1f, 3.7f, 9.3f};
  }
  return sum / weight;
}

cv::Mat textMask(const std::string& text, int width, int height, int thickness) {
  const int font = cv::FONT_HERSHEY_DUPLEX;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, 1.0, thickness, &baseline);
  const double scale = std::min(0.9 * width / size.width, 0.8 * height / (size.height + baseline));
  const cv::Size scaled = cv::getTextSize(text, font, scale, thickness, &baseline);
  cv::Mat mask(height, width, CV_8U, cv::Scalar(0));
  const cv::Point origin((width - scaled.width) / 2, (height + scaled.height) / 2);
  cv::putText(mask, text, origin, font, scale, cv::Scalar(255), thickness, cv::LINE_AA);
  cv::Mat out;
  mask.convertTo(out, CV_32F, 1.0 / 255.0);
  return out;
}

float sampleMask(const cv::Mat& mask, float u, float v) {
  const float x = u * float(mask.cols) - 0.5f, y = v * float(mask.rows) - 0.5f;
  if (!(x > -1 && y > -1 && x < float(mask.cols) && y < float(mask.rows))) return 0;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float tx = x - float(x0), ty = y - float(y0);
  auto at = [&](int xx, int yy) {
    return (xx < 0 || yy < 0 || xx >= mask.cols || yy >= mask.rows) ? 0.0f : mask.at<float>(yy, xx);
  };
  const float top = at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx;
  const float bottom = at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx;
  return top * (1 - ty) + bottom * ty;
}

Vec3 srgbToLinear(Vec3 c) {
  return {image::srgbToLinear(c.x), image::srgbToLinear(c.y), image::srgbToLinear(c.z)};
}

} // namespace btfx::capture
