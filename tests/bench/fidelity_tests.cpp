#include <doctest/doctest.h>

#include <cmath>

#include "bench/fidelity.h"

using namespace btfx;

TEST_CASE("masked PSNR and SSIM: identical images, a known error, and pixels outside the mask ignored") {
  cv::Mat a(32, 40, CV_8UC3), mask(32, 40, CV_8UC1, cv::Scalar(0));
  cv::randu(a, 0, 256);
  mask(cv::Rect(8, 8, 20, 16)).setTo(255);
  const bench::ImageFidelity same = bench::compareMasked(a, a, mask);
  CHECK(same.pixels == 20 * 16);
  CHECK(std::isinf(same.psnr));
  CHECK(same.ssim == doctest::Approx(1.0));
  // Outside the mask anything goes.
  cv::Mat b = a.clone();
  b(cv::Rect(0, 0, 8, 32)).setTo(cv::Scalar(0, 0, 0));
  CHECK(std::isinf(bench::compareMasked(a, b, mask).psnr));
  // Inside: every code off by 4 (a uniform shift) is MSE 16: PSNR 10 log10(255^2 / 16) = 36.09 dB. SSIM
  // of a shifted image stays near 1 (structure kept) but below it.
  cv::Mat c = a.clone();
  c.forEach<cv::Vec3b>([](cv::Vec3b& p, const int*) {
    for (int k = 0; k < 3; ++k) p[k] = uint8_t(p[k] < 128 ? p[k] + 4 : p[k] - 4);
  });
  const bench::ImageFidelity shifted = bench::compareMasked(a, c, mask);
  CHECK(shifted.psnr == doctest::Approx(10 * std::log10(255.0 * 255.0 / 16.0)).epsilon(1e-9));
  CHECK(shifted.ssim < 1.0);
  CHECK(shifted.ssim > 0.9);
  // Noise: worse than the shift in both measures.
  cv::Mat noise(a.size(), CV_8UC3), d;
  cv::randu(noise, 0, 64);
  cv::add(a, noise, d);
  const bench::ImageFidelity noisy = bench::compareMasked(a, d, mask);
  CHECK(noisy.psnr < shifted.psnr);
  CHECK(noisy.ssim < shifted.ssim);
}
