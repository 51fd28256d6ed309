#include <doctest/doctest.h>

#include <cmath>

#include "base/error.h"
#include "engine/render/lit_mesh_pass.h"
#include "engine/vk/render_target.h"
#include "image/srgb.h"
#include "support/gpu_fixture.h"
#include "support/image_check.h"

using namespace btfx;

namespace {

float luminance(const float* p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

} // namespace

TEST_CASE("image diff: a lit torus through the raster path matches its reference") {
  test::GpuFixture gpu;
  const image::ImageData image = engine::renderLitMesh(gpu.device(), engine::defaultLitMeshScene(256, 192));
  test::checkAgainstReference("lit_torus", image);
}

TEST_CASE("a mesh lands where the camera model projects it, front faces out") {
  test::GpuFixture gpu;
  engine::LitMeshScene scene;
  const glm::dvec3 centre(0.3, -0.2, 0.1);
  scene.mesh = engine::makeSphere(0.08f, 48, 24);
  const glm::vec3 offset(centre);
  for (size_t i = 0; i < scene.mesh.positions.size(); ++i) scene.mesh.positions[i] += offset[int(i % 3)];
  scene.camera = engine::lookAtCamera({0.5, 1.0, 3.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 30.0, 320, 240);
  scene.lightDirection = {1.0f, 0.0f, 0.0f}; // from +x only
  scene.ambient = 0.0f;
  scene.background = {0, 0, 0, 1};
  const image::ImageData image = engine::renderLitMesh(gpu.device(), scene);

  // Coverage centroid against the projected centre (alpha marks coverage: the background's alpha is 1
  // too, so use the colour of a full-ambient render instead).
  scene.ambient = 1.0f;
  const image::ImageData coverage = engine::renderLitMesh(gpu.device(), scene);
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < coverage.height; ++y)
    for (int x = 0; x < coverage.width; ++x)
      if (luminance(coverage.pixel(x, y)) > 0.1f) sx += x, sy += y, n += 1;
  REQUIRE(n > 50);
  const glm::dvec2 expected = scene.camera.project(centre);
  CHECK(std::abs(sx / n - expected.x) < 0.5);
  CHECK(std::abs(sy / n - expected.y) < 0.5);

  // The side facing the light (+x, right in the image) is lit and the far side is dark: with inverted
  // winding or culling the inside of the sphere would show and the sides would swap.
  const glm::dvec2 lit = scene.camera.project(centre + glm::dvec3(0.07, 0, 0));
  const glm::dvec2 dark = scene.camera.project(centre - glm::dvec3(0.07, 0, 0));
  CHECK(luminance(image.pixel(int(std::lround(lit.x)), int(std::lround(lit.y)))) > 0.3f);
  CHECK(luminance(image.pixel(int(std::lround(dark.x)), int(std::lround(dark.y)))) < 0.02f);
}

TEST_CASE("an 8-bit sRGB target: every code reads back as the linear value that encodes to it, in both channel orders") {
  test::GpuFixture gpu;
  for (const VkFormat format : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB}) {
    CAPTURE(int(format));
    REQUIRE(engine::RenderTarget::supportsColorFormat(format));
    // Every code, pixel c holding code c (red), 255 - c (green), c / 2 (blue) and alpha c, copied in.
    engine::RenderTarget target(gpu.device(), 16, 16, false, format);
    CHECK(target.colorFormat() == format);
    std::vector<uint8_t> codes(16 * 16 * 4);
    const bool bgra = format == VK_FORMAT_B8G8R8A8_SRGB;
    for (int c = 0; c < 256; ++c) {
      uint8_t* p = &codes[size_t(c) * 4];
      p[bgra ? 2 : 0] = uint8_t(c), p[1] = uint8_t(255 - c), p[bgra ? 0 : 2] = uint8_t(c / 2), p[3] = uint8_t(c);
    }
    engine::Buffer background(gpu.device(), codes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, engine::MemoryUse::Upload);
    background.write(codes.data(), codes.size());
    engine::FrameContext frames(gpu.device(), 1);
    engine::Frame& f = frames.begin();
    target.begin(f.cmd(), background);
    target.end(f.cmd());
    const engine::Readback r = target.recordReadback(f);
    frames.submit();
    frames.wait();
    const image::ImageData image = r.image();
    int wrong = 0;
    for (int c = 0; c < 256; ++c) {
      const float* p = &image.rgba[size_t(c) * 4];
      wrong += image::linearToSrgb8(p[0]) != c;
      wrong += image::linearToSrgb8(p[1]) != 255 - c;
      wrong += image::linearToSrgb8(p[2]) != c / 2;
      wrong += std::lround(p[3] * 255.0f) != c;
    }
    CHECK(wrong == 0);
  }
  CHECK_FALSE(engine::RenderTarget::supportsColorFormat(VK_FORMAT_R16G16B16A16_SFLOAT));
  CHECK_THROWS_AS(engine::RenderTarget(gpu.device(), 4, 4, false, VK_FORMAT_R16G16B16A16_SFLOAT), Failure);
}
