// `btfx view --script` files (scene/view_script.h): what reads, in which order a frame's input comes,
// and every bad key or value an Input error naming the file and the key's path.
#include <doctest/doctest.h>

#include <unistd.h>

#include <fstream>

#include "scene/view_script.h"
#include "support/test_data.h"

using namespace btfx;
namespace fs = std::filesystem;

namespace {

const fs::path& dir() {
  // One folder a process: ctest runs each test case as its own process, two at a time, and a shared
  // folder would be emptied by one while the other writes into it.
  static const fs::path d = test::freshDir(("view_script-" + std::to_string(::getpid())).c_str());
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p) << text;
  return p;
}

// The error readViewScript gives for `text`.
Error errorOf(const std::string& text) {
  const fs::path p = write("bad.json", text);
  try {
    (void)scene::readViewScript(p);
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().file == p.string());
    return f.error();
  }
  FAIL("readViewScript accepted: " << text);
  return {};
}

} // namespace

TEST_CASE("a view script reads: frames, ranges, keys, drags, the wheel, cameras, resizes and screenshots") {
  const fs::path p = write("good.json", R"({
    "version": 1, "step_s": 0.25, "frames": 8,
    "events": [
      {"frame": 0, "keys": ["space", "a"], "screenshot": "zero.png"},
      {"frames": [2, 4], "orbit": [10, -2]},
      {"frame": 3, "pan": [1, 2], "zoom": -1.5, "light": [30, 0], "keys": ["c"]},
      {"frame": 5, "camera": {"eye": [0, 1, 4], "target": [0, 0, 0], "fov_y_deg": 30}, "resize": [200, 100]},
      {"frame": 5, "screenshot": "five.EXR"}
    ]})");
  const scene::ViewScript s = scene::readViewScript(p);
  CHECK(s.file == p);
  REQUIRE(s.stepSeconds);
  CHECK(*s.stepSeconds == 0.25);
  REQUIRE(s.frames.size() == 8);

  REQUIRE(s.frames[0].inputs.size() == 1);
  CHECK(s.frames[0].inputs[0].keys == std::vector<engine::Key>{engine::Key::Space, engine::Key::A});
  CHECK(s.frames[0].screenshots == std::vector<fs::path>{"zero.png"});
  CHECK(s.frames[1].inputs.empty());
  for (size_t f : {2, 4}) {
    REQUIRE(s.frames[f].inputs.size() == 1);
    const engine::WindowInput& in = s.frames[f].inputs[0];
    CHECK(in.left);
    CHECK_FALSE(in.right);
    CHECK_FALSE(in.shift);
    CHECK(in.dx == 10);
    CHECK(in.dy == -2);
  }
  SUBCASE("one frame's inputs: the range's orbit (earlier in the file), then keys, pan, zoom, light") {
    const auto& in = s.frames[3].inputs;
    REQUIRE(in.size() == 5);
    CHECK(in[0].left);
    CHECK(in[1].keys == std::vector<engine::Key>{engine::Key::C});
    CHECK((in[2].right && !in[2].left && in[2].dx == 1 && in[2].dy == 2));
    CHECK(in[3].scroll == -1.5);
    CHECK((in[4].left && in[4].shift && in[4].dx == 30));
  }
  REQUIRE(s.frames[5].camera);
  CHECK(s.frames[5].camera->eye == glm::dvec3(0, 1, 4));
  CHECK(s.frames[5].camera->fovYDeg == 30);
  REQUIRE(s.frames[5].resize);
  CHECK((*s.frames[5].resize == std::array<int, 2>{200, 100}));
  CHECK(s.frames[5].screenshots == std::vector<fs::path>{"five.EXR"});
  CHECK(s.frames[7].inputs.empty());
}

TEST_CASE("a script without \"frames\" lasts until its last event; without step_s the command chooses") {
  const scene::ViewScript s = scene::readViewScript(write("short.json", R"({"events": [{"frame": 2, "keys": ["right"]}]})"));
  CHECK(s.frames.size() == 3);
  CHECK_FALSE(s.stepSeconds);
}

TEST_CASE("every key name reads back as its key") {
  for (engine::Key k : {engine::Key::Space, engine::Key::Right, engine::Key::Left, engine::Key::C, engine::Key::A,
                        engine::Key::F, engine::Key::S, engine::Key::H, engine::Key::Escape})
    CHECK(engine::keyFromName(engine::keyName(k)) == k);
  CHECK_FALSE(engine::keyFromName("x"));
}

TEST_CASE("bad view scripts are Input errors naming the file and the key") {
  struct Case {
    const char* text;
    const char* field;
    const char* message;
  };
  const Case cases[] = {
      {R"({"events": [{"frame": 0, "keys": ["a"]}], "step": 1})", "step", "did you mean \"step_s\""},
      {R"({"events": [{"frame": 0, "kees": ["a"]}]})", "events[0].kees", "did you mean \"keys\""},
      {R"({"events": [{"frame": 0, "keys": ["q"]}]})", "events[0].keys[0]", "no key \"q\"; the viewer's keys are space, right"},
      {R"({"events": [{"frame": 0, "keys": "a"}]})", "events[0].keys", "expected an array"},
      {R"({"events": [{"frame": 0, "keys": [1]}]})", "events[0].keys[0]", "expected a string"},
      {R"({"events": [{"frame": 0, "keys": []}]})", "events[0].keys", "at least one key"},
      {R"({"events": [{"frame": -1, "keys": ["a"]}]})", "events[0].frame", "expected an integer in [0, "},
      {R"({"events": [{"frame": 1.5, "keys": ["a"]}]})", "events[0].frame", "expected an integer"},
      {R"({"events": [{"keys": ["a"]}]})", "events[0]", "exactly one of \"frame\""},
      {R"({"events": [{"frame": 0, "frames": [0, 1], "keys": ["a"]}]})", "events[0]", "exactly one of \"frame\""},
      {R"({"events": [{"frames": [3, 1], "keys": ["a"]}]})", "events[0].frames[1]", "expected an integer in [3, "},
      {R"({"events": [{"frames": [1, 2], "screenshot": "a.png"}]})", "events[0].screenshot", "one file"},
      {R"({"events": [{"frame": 0, "screenshot": "a.jpg"}]})", "events[0].screenshot", "expected a .png or .exr file name"},
      {R"({"events": [{"frame": 0, "orbit": [1]}]})", "events[0].orbit", "expected [dx, dy] in pixels"},
      {R"({"events": [{"frame": 0, "light": ["x", 1]}]})", "events[0].light[0]", "expected a number"},
      {R"({"events": [{"frame": 0, "zoom": 1000}]})", "events[0].zoom", "expected a number in [-100, 100]"},
      {R"({"events": [{"frame": 0, "resize": [8, 100]}]})", "events[0].resize[0]", "expected an integer in [16, 8192]"},
      {R"({"events": [{"frame": 0, "camera": {"eye": [0, 0, 1], "target": [0, 0, 1]}}]})", "events[0].camera.target", "at the eye"},
      {R"({"events": [{"frame": 0, "camera": {"eye": [0, 0, 1]}}]})", "events[0].camera.target", "missing field"},
      {R"({"events": [{"frame": 0, "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov_y_dg": 3}}]})", "events[0].camera.fov_y_dg",
       "did you mean \"fov_y_deg\""},
      {R"({"events": [{"frame": 0}]})", "events[0]", "does nothing"},
      {R"({"events": []})", "events", "at least one event"},
      {R"({"frames": 3})", "events", "missing field"},
      {R"({"frames": 2, "events": [{"frame": 2, "keys": ["a"]}]})", "frames", "lasts 2 frames but an event is at frame 2"},
      {R"({"version": 2, "events": [{"frame": 0, "keys": ["a"]}]})", "version", "expected an integer in [1, 1]"},
      {R"({"step_s": 0, "events": [{"frame": 0, "keys": ["a"]}]})", "step_s", "expected a number in"},
  };
  for (const Case& c : cases) {
    const std::string text = c.text;
    CAPTURE(text);
    const Error e = errorOf(c.text);
    CAPTURE(e.describe());
    CHECK(e.field == c.field);
    CHECK(e.message.find(c.message) != std::string::npos);
  }
}

TEST_CASE("a missing script and bad JSON name the file") {
  const fs::path missing = dir() / "no-such-script.json";
  try {
    (void)scene::readViewScript(missing);
    FAIL("a missing script read");
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().file == missing.string());
  }
  CHECK(errorOf(R"({"events": [)").field.find("byte") == 0);
}
