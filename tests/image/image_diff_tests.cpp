#include <doctest/doctest.h>

#include <cmath>

#include "image/image_diff.h"

using namespace btfx;

namespace {

image::ImageData gradient(int w, int h) {
  image::ImageData img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      p[0] = float(x) / float(w), p[1] = float(y) / float(h), p[2] = 0.5f, p[3] = 1.0f;
    }
  return img;
}

} // namespace

TEST_CASE("image comparison counts failing pixels against the tolerance") {
  const image::ImageData ref = gradient(40, 30);
  SUBCASE("identical images pass with infinite PSNR") {
    const image::DiffReport r = image::compareImages(ref, ref, {});
    CHECK(r.passed);
    CHECK(std::isinf(r.psnr));
    CHECK(r.maxDifference == 0);
  }
  SUBCASE("one changed pixel fails a zero-fraction bound and passes a looser one") {
    image::ImageData changed = ref;
    changed.pixel(3, 4)[1] = 1.0f - changed.pixel(3, 4)[1];
    const image::DiffReport strict = image::compareImages(changed, ref, {2, 0.0});
    CHECK_FALSE(strict.passed);
    CHECK(strict.failingPixels == 1);
    CHECK(strict.maxDifference > 2);
    CHECK(strict.difference.pixel(3, 4)[1] > 0.0f);
    CHECK(strict.difference.pixel(0, 0)[1] == 0.0f);
    CHECK(image::compareImages(changed, ref, {2, 0.01}).passed);
  }
  SUBCASE("a difference within the per-channel tolerance passes") {
    image::ImageData nudged = ref;
    for (float& v : nudged.rgba) v = image::srgbToLinear(std::min(1.0f, image::linearToSrgb(v) + 1.0f / 255.0f));
    const image::DiffReport r = image::compareImages(nudged, ref, {2, 0.0});
    CHECK(r.passed);
    CHECK(r.maxDifference <= 2);
    CHECK(r.psnr > 45.0);
  }
  SUBCASE("images of different sizes never pass") {
    const image::DiffReport r = image::compareImages(gradient(40, 31), ref, {});
    CHECK_FALSE(r.sameSize);
    CHECK_FALSE(r.passed);
  }
}

TEST_CASE("a covered-only comparison ignores what the render does not cover, and a PSNR bound holds") {
  const image::ImageData photo = gradient(40, 30);
  image::ImageData render = photo;
  // The left half is "background" in the render: transparent and unlike the photograph.
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 20; ++x) {
      float* p = render.pixel(x, y);
      p[0] = p[1] = p[2] = 0.0f, p[3] = 0.0f;
    }
  CHECK_FALSE(image::compareImages(render, photo, {2, 0.001}).passed);
  image::DiffTolerance covered{2, 0.001};
  covered.coveredOnly = true;
  const image::DiffReport r = image::compareImages(render, photo, covered);
  CHECK(r.passed);
  CHECK(r.comparedPixels == 20 * 30);
  // A PSNR bound: a small offset everywhere passes a per-channel tolerance but not a high PSNR bound.
  image::ImageData offset = photo;
  for (float& v : offset.rgba) v = std::min(1.0f, v * 1.02f);
  image::DiffTolerance bound{10, 0.0};
  CHECK(image::compareImages(offset, photo, bound).passed);
  bound.minPsnr = 60;
  CHECK_FALSE(image::compareImages(offset, photo, bound).passed);
  // Nothing covered is no evidence: it fails.
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) render.pixel(x, y)[3] = 0.0f;
  CHECK_FALSE(image::compareImages(render, photo, covered).passed);
}
