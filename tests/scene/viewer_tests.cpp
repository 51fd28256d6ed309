// Interactive playback without a window (scene/viewer.h): what keys, drags and resizes do to the time,
// the camera, the light, the path and the size of what is drawn; the title's statistics.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>

#include "image/image_data.h"
#include "image/image_diff.h"
#include "scene/viewer.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"
#include "grey_square.h"

using namespace btfx;
namespace fs = std::filesystem;

namespace {

// The grey square on a CG floor that shows where the light is, two cameras, 4 frames/s for 2 s.
constexpr const char* kScene = R"({"version": 2, "image_size": [64, 48], "background": [0, 0, 0],
  "cameras": [{"name": "top", "look_at": {"eye": [0, 3, 3], "target": [0, 0, 0]}},
              {"name": "side", "look_at": {"eye": [3, 1, 0], "target": [0, 0, 0]}}],
  "lights": [{"azimuth_deg": 0, "elevation_deg": 40, "shadows": false}],
  "objects": [{"name": "square", "model": "square.btfm"}],
  "meshes": [{"primitive": {"plane": [6, 6]}, "translation": [0, -0.2, 0], "material": {"roughness": 0.3}}],
  "animation": {"fps": 4, "duration_s": 2}})";

struct Playback {
  fs::path dir;
  test::GpuFixture gpu;
  scene::Scene scene;
  engine::FrameContext frames;
  std::FILE* log = std::tmpfile();
  scene::Viewer viewer;

  explicit Playback(const char* name, const scene::RenderOptions& options = {}, const std::string& sceneText = kScene)
      : dir(prepare(name, sceneText)), scene(scene::readScene(dir / "scene.json")), frames(gpu.device()),
        viewer(gpu.device(), scene, options, log) {}
  ~Playback() {
    frames.wait();
    std::fclose(log);
  }
  static fs::path prepare(const char* name, const std::string& sceneText) {
    const fs::path d = test::freshDir(name);
    format::writeModel(d / "square.btfm", test::greySquare());
    format::writeModel(d / "dark_square.btfm", test::greySquare(100.0f));
    std::ofstream(d / "scene.json") << sceneText;
    return d;
  }
  bool press(engine::Key key) {
    engine::WindowInput in;
    in.keys = {key};
    return viewer.handle(in, frames);
  }
  void drag(double dx, double dy, bool shift) {
    engine::WindowInput in;
    in.dx = dx, in.dy = dy, in.left = true, in.shift = shift;
    viewer.handle(in, frames);
  }
  // Draws a frame and reads it back through a screenshot file.
  image::ImageData draw(const std::string& name) {
    viewer.record(frames.begin());
    frames.submit();
    viewer.screenshot(dir / (name + ".png"), frames);
    return image::readImage(dir / (name + ".png"));
  }
};

bool same(const image::ImageData& a, const image::ImageData& b) { return image::compareImages(a, b, {}).passed; }

} // namespace

TEST_CASE("viewer keys: space pauses, right and left step a scene frame, the animation loops, escape quits") {
  Playback p("viewer_keys");
  CHECK(p.viewer.playing());
  p.viewer.advance(0.5);
  CHECK(p.viewer.time() == doctest::Approx(0.5));
  CHECK(p.press(engine::Key::Space));
  CHECK_FALSE(p.viewer.playing());
  p.viewer.advance(1.0);
  CHECK(p.viewer.time() == doctest::Approx(0.5)); // paused
  p.press(engine::Key::Right);
  CHECK(p.viewer.time() == doctest::Approx(0.75)); // 1 / fps
  p.press(engine::Key::Left);
  p.press(engine::Key::Left);
  p.press(engine::Key::Left);
  CHECK(p.viewer.time() == 0.0); // not before the start
  p.press(engine::Key::Space);
  p.viewer.advance(2.25);
  CHECK(p.viewer.time() == doctest::Approx(0.25)); // 2 s long: loops
  CHECK_FALSE(p.press(engine::Key::Escape));
}

TEST_CASE("viewer switches: the next camera, a light drag (which accumulates) and the path change the picture") {
  Playback p("viewer_switches");
  p.press(engine::Key::Space); // a still frame
  const image::ImageData base = p.draw("base");
  REQUIRE(base.width == 64);

  p.press(engine::Key::C);
  CHECK_FALSE(same(p.draw("side"), base));
  p.press(engine::Key::C); // back to the first camera
  CHECK(same(p.draw("top"), base));

  p.drag(0, 60, true); // 18 degrees higher: the floor is lit more
  const image::ImageData oneDrag = p.draw("one_drag");
  CHECK_FALSE(same(oneDrag, base));
  p.drag(0, -30, true);
  p.drag(0, -30, true); // two halves back: where it started
  CHECK(same(p.draw("dragged_back"), base));

  p.drag(40, 0, false); // an orbit
  CHECK_FALSE(same(p.draw("orbit"), base));

  p.press(engine::Key::F);
  CHECK(p.viewer.title("s", 0, 0).find("factored path") != std::string::npos);
  p.press(engine::Key::F);
  CHECK(p.viewer.title("s", 0, 0).find("decode path") != std::string::npos);
}

TEST_CASE("viewer resize: the frame is drawn at the new size, and the camera still sees the scene") {
  Playback p("viewer_resize");
  p.press(engine::Key::Space);
  const image::ImageData before = p.draw("before");
  p.viewer.resize(32, 24, p.frames);
  const image::ImageData after = p.draw("after");
  CHECK(after.width == 32);
  CHECK(after.height == 24);
  // The camera follows the size: the square is still in the middle of the frame (code 200: 0.58 linear).
  CHECK(after.rgba[4 * (12 * 32 + 16)] > 0.3f);
  CHECK(before.rgba[4 * (24 * 64 + 32)] > 0.3f);
  p.viewer.resize(64, 48, p.frames);
  CHECK(same(p.draw("back"), before));
}

TEST_CASE("viewer title: frame times, textures decoded, cache fill, polygons, the model's size and terms") {
  Playback p("viewer_title");
  p.draw("first");
  const std::string title = p.viewer.title("scene.json", 12.5, 20.0);
  CAPTURE(title);
  CHECK(title.find("btfx view scene.json: 12.5 ms (worst 20.0)") == 0);
  CHECK(title.find("textures decoded, cache ") != std::string::npos);
  CHECK(title.find("cache 0/") == std::string::npos); // the first frame filled some
  CHECK(title.find("2 polygons") != std::string::npos);
  CHECK(title.find(" MB ") != std::string::npos);
  CHECK(title.find(" terms tpe3, decode path") != std::string::npos);
}

TEST_CASE("viewer models: m steps through the models the scene names for an object; with one, it says so") {
  std::string text = kScene;
  const std::string one = "\"model\": \"square.btfm\"";
  text.replace(text.find(one), one.size(), "\"model\": [\"square.btfm\", \"dark_square.btfm\"]");
  Playback p("viewer_models", {}, text);
  p.press(engine::Key::Space);
  const image::ImageData first = p.draw("first");
  p.press(engine::Key::M);
  const image::ImageData dark = p.draw("dark");
  CHECK_FALSE(same(dark, first));
  // The square's middle: code 100 (0.13 linear) where code 200 (0.58) was.
  const size_t middle = (size_t(dark.height / 2) * dark.width + dark.width / 2) * 4;
  CHECK(dark.rgba[middle] < first.rgba[middle]);
  p.press(engine::Key::M); // back to the first
  CHECK(same(p.draw("again"), first));

  Playback single("viewer_models_single");
  single.press(engine::Key::M);
  std::rewind(single.log);
  char line[128] = {};
  std::string log;
  while (std::fgets(line, sizeof line, single.log)) log += line;
  CHECK(log.find("one model an object") != std::string::npos);
}

TEST_CASE("viewer p: decoding ahead off and on; an orbit draws the same pictures either way") {
  Playback ahead("viewer_ahead"), plain("viewer_no_ahead");
  plain.press(engine::Key::P);
  CHECK(plain.viewer.title("s", 0, 0).find("no decoding ahead") != std::string::npos);
  CHECK(ahead.viewer.title("s", 0, 0).find("no decoding ahead") == std::string::npos);
  ahead.press(engine::Key::Space), plain.press(engine::Key::Space); // still, but for the orbit
  for (int i = 0; i < 6; ++i) {
    ahead.drag(12, 0, false), plain.drag(12, 0, false); // a steady orbit: the motion decoding ahead predicts
    const std::string name = "orbit_" + std::to_string(i);
    CHECK(same(ahead.draw(name), plain.draw(name)));
  }
  plain.press(engine::Key::F); // a rebuilt renderer keeps the switch
  CHECK(plain.viewer.title("s", 0, 0).find("no decoding ahead") != std::string::npos);
  plain.press(engine::Key::P);
  CHECK(plain.viewer.title("s", 0, 0).find("no decoding ahead") == std::string::npos);
}

TEST_CASE("viewer in the window's 8-bit sRGB format: the float frame's picture to within one code, lights, background image and all") {
  // Two lights (the second light's draw adds to the first's) and a background image.
  const fs::path dir = test::freshDir("viewer_8bit");
  image::ImageData backdrop(8, 6);
  for (size_t i = 0; i < backdrop.rgba.size(); i += 4)
    backdrop.rgba[i] = 0.2f + 0.01f * float(i % 32), backdrop.rgba[i + 1] = 0.1f, backdrop.rgba[i + 2] = 0.5f, backdrop.rgba[i + 3] = 1;
  image::writeImage(dir / "backdrop.png", backdrop);
  std::string text = kScene;
  text.replace(text.find(R"("background": [0, 0, 0])"), 23, R"("background_image": ")" + (dir / "backdrop.png").string() + "\"");
  text.replace(text.find(R"("shadows": false}])"), 18, R"("shadows": false}, {"azimuth_deg": 90, "elevation_deg": 60, "intensity": 0.5}])");
  scene::RenderOptions display;
  display.colorFormat = VK_FORMAT_B8G8R8A8_SRGB;
  Playback floats("viewer_8bit_float", {}, text), codes("viewer_8bit_codes", display, text);
  floats.press(engine::Key::Space), codes.press(engine::Key::Space);
  CHECK(codes.viewer.target().colorFormat() == VK_FORMAT_B8G8R8A8_SRGB);
  const image::ImageData a = floats.draw("frame"), b = codes.draw("frame");
  const image::DiffReport r = image::compareImages(b, a, {.perChannel = 1, .maxFailingFraction = 0});
  CHECK_MESSAGE(r.passed, "largest difference " << r.maxDifference << " codes in " << r.failingPixels << " pixels");
  // Resized, the 8-bit target keeps its format.
  codes.viewer.resize(32, 24, codes.frames);
  CHECK(codes.viewer.target().colorFormat() == VK_FORMAT_B8G8R8A8_SRGB);
  CHECK(codes.draw("small").width == 32);
}
