// Shadows in composed scenes (scene/scene_renderer.h): a CG box shadows a captured object below it, a
// captured object shadows the CG floor below it, and what no shadow reaches is the same picture as with
// shadows off. The captured object is a flat square whose textures are one grey under every condition,
// so any change in its pixels is the shadow's.
#include <doctest/doctest.h>

#include <fstream>

#include "format/model_format.h"
#include "scene/scene_renderer.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"
#include "grey_square.h"

using namespace btfx;
namespace fs = std::filesystem;

namespace {

std::string sceneText(bool shadows) {
  return std::string(R"({"version": 2, "image_size": [320, 240], "background": [0, 0, 0], "ambient": [0.1, 0.1, 0.1],
    "cameras": [{"look_at": {"eye": [0, 6, 6], "target": [0, -0.5, 0], "fov_y_deg": 45}}],
    "lights": [{"direction": [0, 1, 0], "shadow_strength": 0.8, "shadows": )") +
         (shadows ? "true" : "false") + R"(}],
    "objects": [{"name": "left", "model": "square.btfm", "translation": [-1.5, 0, 0]},
                {"name": "right", "model": "square.btfm", "translation": [1.5, 0, 0]}],
    "meshes": [{"name": "box", "primitive": {"box": [0.4, 0.4, 0.4]}, "translation": [-1.5, 1, 0]},
               {"name": "floor", "primitive": {"plane": [8, 8]}, "translation": [0, -1, 0],
                "material": {"base_color": [0.6, 0.6, 0.6], "roughness": 1}}]})";
}

float luminanceAt(const image::ImageData& image, const engine::Camera& camera, glm::dvec3 world) {
  const glm::dvec2 p = camera.project(world);
  const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
  REQUIRE((x >= 0 && y >= 0 && x < image.width && y < image.height));
  const float* rgba = &image.rgba[4 * (size_t(y) * size_t(image.width) + size_t(x))];
  return (rgba[0] + rgba[1] + rgba[2]) / 3.0f;
}

} // namespace

TEST_CASE("shadows: CG on captured, captured on CG, and nothing else changes") {
  const fs::path dir = test::freshDir("scene_shadows");
  format::writeModel(dir / "square.btfm", test::greySquare());
  std::ofstream(dir / "on.json") << sceneText(true);
  std::ofstream(dir / "off.json") << sceneText(false);
  test::GpuFixture gpu;
  const scene::Scene on = scene::readScene(dir / "on.json"), off = scene::readScene(dir / "off.json");
  scene::SceneRenderer withShadows(gpu.device(), on, {}), without(gpu.device(), off, {});
  const image::ImageData a = withShadows.render(0), b = without.render(0);
  const engine::Camera camera = on.cameras[0].at(0, on.width, on.height);

  const glm::dvec3 onLeftSquareUnderBox(-1.5, 0, 0.05), onLeftSquareInLight(-1.5, 0, -0.42);
  const glm::dvec3 onFloorUnderRightSquare(1.5, -1, -0.4), onFloorInLight(1.5, -1, -1.5);
  // The box takes 80% of the light from the captured square below it; the square from the floor.
  CHECK(luminanceAt(a, camera, onLeftSquareUnderBox) < 0.5f * luminanceAt(b, camera, onLeftSquareUnderBox));
  CHECK(luminanceAt(a, camera, onFloorUnderRightSquare) < 0.6f * luminanceAt(b, camera, onFloorUnderRightSquare));
  // Where no shadow falls (and the captured squares cast none on themselves), the same picture.
  CHECK(luminanceAt(a, camera, onLeftSquareInLight) == doctest::Approx(luminanceAt(b, camera, onLeftSquareInLight)).epsilon(1e-4));
  CHECK(luminanceAt(a, camera, onFloorInLight) == doctest::Approx(luminanceAt(b, camera, onFloorInLight)).epsilon(1e-4));
  // The floor lies below everything it could shadow, so its map draw is left out; the box above the
  // left square is drawn (its shadow is checked above).
  CHECK(withShadows.shadowCastersSkipped() == 1);
  const glm::dvec3 rightSquareCentre(1.5, 0, 0);
  CHECK(luminanceAt(a, camera, rightSquareCentre) == doctest::Approx(luminanceAt(b, camera, rightSquareCentre)).epsilon(1e-4));
  CHECK(luminanceAt(b, camera, rightSquareCentre) > 0.3f); // the square is drawn: code 200 is 0.58 linear
}

TEST_CASE("depth read back with a frame: camera-space depth of captured and CG surfaces, infinity where nothing is drawn") {
  const fs::path dir = test::freshDir("scene_depth");
  format::writeModel(dir / "square.btfm", test::greySquare());
  std::ofstream(dir / "scene.json") << sceneText(true);
  test::GpuFixture gpu;
  const scene::Scene s = scene::readScene(dir / "scene.json");
  scene::RenderOptions options;
  options.depth = true;
  scene::SceneRenderer renderer(gpu.device(), s, options);
  const image::ImageData image = renderer.render(0);
  REQUIRE(image.depth.size() == size_t(image.width) * size_t(image.height));
  const engine::Camera camera = s.cameras[0].at(0, s.width, s.height);
  const auto depthAt = [&](glm::dvec3 world) {
    const glm::dvec2 p = camera.project(world);
    return double(image.depth[size_t(std::lround(p.y)) * size_t(image.width) + size_t(std::lround(p.x))]);
  };
  const auto cameraDepth = [&](glm::dvec3 world) { return (camera.worldToCamera * glm::dvec4(world, 1.0)).z; };
  for (const glm::dvec3 p : {glm::dvec3(1.5, 0, 0), glm::dvec3(-1.5, 0, -0.42), glm::dvec3(3, -1, -2), glm::dvec3(-3, -1, 2)}) {
    CAPTURE(p.x);
    CAPTURE(p.y);
    CAPTURE(p.z);
    CHECK(depthAt(p) == doctest::Approx(cameraDepth(p)).epsilon(5e-3)); // the nearest pixel centre, on a slanted floor
  }
  CHECK(std::isinf(image.depth[0])); // the top-left corner sees past the floor
  // Without the option, no depth is read.
  CHECK(scene::SceneRenderer(gpu.device(), s, {}).render(0).depth.empty());
}

TEST_CASE("a background image is stretched over the frame, behind everything; --transparent leaves it out") {
  const fs::path dir = test::freshDir("scene_background");
  image::ImageData gradient(40, 30);
  for (int y = 0; y < gradient.height; ++y)
    for (int x = 0; x < gradient.width; ++x) {
      float* p = gradient.pixel(x, y);
      p[0] = float(x) / 39.0f, p[1] = float(y) / 29.0f, p[2] = 0.25f, p[3] = 1.0f;
    }
  image::writeImage(dir / "sky.exr", gradient);
  std::ofstream(dir / "scene.json") << R"({"version": 2, "image_size": [80, 60], "background_image": "sky.exr",
    "cameras": [{"look_at": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov_y_deg": 40}}],
    "lights": [{"direction": [0, 0, 1]}],
    "meshes": [{"primitive": {"sphere": 0.5}, "material": {"base_color": [0.9, 0.1, 0.1], "roughness": 1}}]})";
  test::GpuFixture gpu;
  const scene::Scene s = scene::readScene(dir / "scene.json");
  CHECK(s.backgroundImage == dir / "sky.exr");
  const image::ImageData frame = scene::SceneRenderer(gpu.device(), s, {}).render(0);
  const image::ImageData expected = image::resizeImage(image::readImage(dir / "sky.exr"), 80, 60);
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{79, 0}, std::pair{0, 59}, std::pair{79, 59}, std::pair{10, 30}})
    for (int c = 0; c < 4; ++c) {
      CAPTURE(x);
      CAPTURE(y);
      CHECK(frame.pixel(x, y)[c] == expected.pixel(x, y)[c]); // copied in as it is
    }
  CHECK(frame.pixel(40, 30)[0] > 2.0f * frame.pixel(40, 30)[1]); // the red sphere in front of it
  CHECK(expected.pixel(79, 0)[0] > 0.9f);                         // the gradient reaches the right edge
  scene::RenderOptions transparent;
  transparent.transparent = true;
  CHECK(scene::SceneRenderer(gpu.device(), s, transparent).render(0).pixel(0, 0)[3] == 0.0f);
}

TEST_CASE("a shadow map is kept while its light and every caster stay where they were, and redrawn when one moves") {
  const fs::path dir = test::freshDir("scene_shadow_reuse");
  format::writeModel(dir / "square.btfm", test::greySquare());
  std::string text = sceneText(true);
  // The box moves from t = 1 s to 2 s; the light and the squares stay.
  const std::string fixedBox = R"("translation": [-1.5, 1, 0]})";
  REQUIRE(text.find(fixedBox) != std::string::npos);
  text.replace(text.find(fixedBox), fixedBox.size(), R"("translation": {"keys": [[1, [-1.5, 1, 0]], [2, [-1.0, 1, 0.3]]]}})");
  std::ofstream(dir / "moving.json") << text;
  test::GpuFixture gpu;
  const scene::Scene scene = scene::readScene(dir / "moving.json");
  scene::SceneRenderer kept(gpu.device(), scene, {});
  const image::ImageData first = kept.render(0);
  CHECK(kept.shadowMapsDrawn() == 1);
  CHECK(kept.render(0.5).rgba == first.rgba); // nothing moved before t = 1
  CHECK(kept.shadowMapsDrawn() == 1);
  const image::ImageData moved = kept.render(2);
  CHECK(kept.shadowMapsDrawn() == 2);
  CHECK(moved.rgba != first.rgba); // the box and its shadow moved
  CHECK(kept.render(2).rgba == moved.rgba);
  CHECK(kept.shadowMapsDrawn() == 2);
  // Each picture is the one a renderer that draws its map afresh makes.
  scene::SceneRenderer fresh(gpu.device(), scene, {});
  CHECK(fresh.render(2).rgba == moved.rgba);
  CHECK(kept.render(0).rgba == first.rgba);
  CHECK(kept.shadowMapsDrawn() == 3);
}
