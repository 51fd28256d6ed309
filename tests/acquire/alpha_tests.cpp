// Alpha at the contour (paper 5.2) on a planted mix: a two-colour striped disc over a two-colour
// background, its contour pixels mixed with known alpha; the estimate must recover it.
#include <doctest/doctest.h>

#include <cmath>

#include "acquire/alpha.h"

using namespace btfx::acquire;

TEST_CASE("alpha from the nearest foreground-background link recovers a planted mix") {
  const int size = 160;
  const double cx = 80.3, cy = 79.6, radius = 50;
  const cv::Vec3f f1(0.1f, 0.2f, 0.8f), f2(0.15f, 0.6f, 0.7f); // BGR: red-ish and yellow-ish stripes
  const cv::Vec3f b1(0.3f, 0.12f, 0.08f), b2(0.25f, 0.2f, 0.1f); // blue-grey cloth, two tones
  cv::Mat image(size, size, CV_32FC3), background(size, size, CV_32FC3);
  cv::Mat1b mask(size, size);
  cv::Mat1f truth(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double r = std::hypot(x - cx, y - cy);
      // A soft edge: alpha falls linearly over two pixels across the contour.
      const float alpha = float(std::clamp((radius + 1 - r) / 2, 0.0, 1.0));
      const cv::Vec3f f = ((x / 6) % 2) ? f1 : f2;
      const cv::Vec3f b = ((y / 9) % 2) ? b1 : b2;
      image.at<cv::Vec3f>(y, x) = f * alpha + b * (1 - alpha);
      background.at<cv::Vec3f>(y, x) = b;
      truth(y, x) = alpha;
      mask(y, x) = alpha >= 0.5f ? 255 : 0;
    }
  // Camera noise, 1% of white.
  cv::Mat noise(size, size, CV_32FC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.01);
  image += noise;
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.01);
  background += noise;
  const BoundaryMatte matte(mask, background, AlphaOptions{});
  CHECK(matte.patchCount() > 20);
  ImageMatte imageMatte(matte, image);
  size_t count = 0, close = 0;
  double absError = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      if (!matte.inBand(float(x), float(y)) || truth(y, x) < 0.05f || truth(y, x) > 0.95f) continue;
      const float a = imageMatte.alpha(float(x), float(y), image.at<cv::Vec3f>(y, x));
      const double e = std::abs(double(a) - double(truth(y, x)));
      absError += e;
      close += e < 0.1 ? 1 : 0;
      ++count;
    }
  REQUIRE(count > 300); // the mixed pixels
  MESSAGE("band pixels " << count << ", mean |alpha error| " << absError / double(count) << ", within 0.1: "
                         << double(close) / double(count));
  CHECK(absError / double(count) < 0.03);
  CHECK(double(close) / double(count) > 0.95);
}

TEST_CASE("alpha is 1 on a pure foreground colour and 0 on a pure background colour") {
  PatchClusters c;
  c.valid = true;
  c.foreground = {{0.8f, 0.1f, 0.1f}, {0.7f, 0.2f, 0.1f}};
  c.background = {{0.1f, 0.1f, 0.3f}};
  CHECK(alphaFromClusters(c, {0.8f, 0.1f, 0.1f}) == doctest::Approx(1));
  CHECK(alphaFromClusters(c, {0.1f, 0.1f, 0.3f}) == doctest::Approx(0));
  CHECK(alphaFromClusters(c, {0.45f, 0.1f, 0.2f}) == doctest::Approx(0.5).epsilon(0.01));
  c.valid = false;
  CHECK(alphaFromClusters(c, {0.1f, 0.1f, 0.3f}) == 1);
}
