// readViewScript: `btfx view --script` files (scenes/README.md, "View scripts"), every key checked.
#include "scene/view_script.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "base/json.h"
#include "image/image_data.h"

namespace btfx::scene {
namespace {

constexpr double kMaxPixels = 1e4;   // a drag's pixels in one frame: far beyond any screen
constexpr double kMaxWheel = 100;    // wheel steps in one frame (0.9x zoom each)
constexpr double kMaxCoordinate = 1e6; // world units, as scene files
constexpr double kMaxStep = 1e3;     // scene seconds per frame, as --step

glm::dvec3 vec3(const JsonField& f) {
  const std::vector<double> v = f.numbers(3);
  for (size_t i = 0; i < 3; ++i)
    if (std::abs(v[i]) > kMaxCoordinate) f[i].fail("expected a number in [-1e+06, 1e+06]");
  return {v[0], v[1], v[2]};
}

// [dx, dy] in pixels: a mouse drag.
std::pair<double, double> drag(const JsonField& f) {
  if (!f.isArray() || f.size() != 2) f.fail("expected [dx, dy] in pixels");
  return {f[0].number(-kMaxPixels, kMaxPixels), f[1].number(-kMaxPixels, kMaxPixels)};
}

ScriptCamera camera(const JsonField& f) {
  f.expectKeys({"eye", "target", "fov_y_deg"});
  ScriptCamera c;
  c.eye = vec3(f["eye"]);
  c.target = vec3(f["target"]);
  if (glm::length(c.target - c.eye) < 1e-9) f["target"].fail("the target is at the eye");
  if (f.has("fov_y_deg")) c.fovYDeg = f["fov_y_deg"].number(0.1, 179.0);
  return c;
}

// One event's inputs, in the order the viewer handles them: keys, orbit, pan, zoom, light.
std::vector<engine::WindowInput> inputs(const JsonField& e) {
  std::vector<engine::WindowInput> out;
  if (e.has("keys")) {
    const JsonField keys = e["keys"];
    engine::WindowInput in;
    for (size_t i = 0; i < keys.size(); ++i) {
      const std::string name = keys[i].string();
      const std::optional<engine::Key> key = engine::keyFromName(name);
      if (!key) keys[i].fail("no key \"" + name + "\"; the viewer's keys are " + std::string(engine::keyNames()));
      in.keys.push_back(*key);
    }
    if (in.keys.empty()) keys.fail("expected at least one key name");
    out.push_back(in);
  }
  // A drag is the cursor moving with buttons held, as the window reports it.
  const auto dragInput = [&](const char* key, bool left, bool right, bool shift) {
    if (!e.has(key)) return;
    engine::WindowInput in;
    std::tie(in.dx, in.dy) = drag(e[key]);
    in.left = left, in.right = right, in.shift = shift;
    out.push_back(in);
  };
  dragInput("orbit", true, false, false);
  dragInput("pan", false, true, false);
  if (e.has("zoom")) {
    engine::WindowInput in;
    in.scroll = e["zoom"].number(-kMaxWheel, kMaxWheel);
    out.push_back(in);
  }
  dragInput("light", true, false, true);
  return out;
}

} // namespace

ViewScript readViewScript(const std::filesystem::path& path) {
  const nlohmann::json doc = readJsonFile(path);
  const JsonField root(doc, path.string());
  root.expectKeys({"version", "step_s", "frames", "events"});
  if (root.has("version")) root["version"].integer(1, 1);
  ViewScript script;
  script.file = path;
  if (root.has("step_s")) script.stepSeconds = root["step_s"].number(1e-6, kMaxStep);

  const JsonField events = root["events"];
  if (events.size() == 0) events.fail("expected at least one event");
  struct Placed {
    int first, last;
    ScriptFrame what;
  };
  std::vector<Placed> placed;
  int lastFrame = 0;
  for (size_t i = 0; i < events.size(); ++i) {
    const JsonField e = events[i];
    e.expectKeys({"frame", "frames", "keys", "orbit", "pan", "zoom", "light", "camera", "resize", "screenshot"});
    if (e.has("frame") == e.has("frames")) e.fail("expected exactly one of \"frame\" (a frame number) or \"frames\" ([first, last])");
    Placed p{0, 0, {}};
    if (e.has("frame")) {
      p.first = p.last = int(e["frame"].integer(0, kMaxScriptFrames - 1));
    } else {
      const JsonField range = e["frames"];
      if (range.size() != 2) range.fail("expected [first, last] frame numbers");
      p.first = int(range[0].integer(0, kMaxScriptFrames - 1));
      p.last = int(range[1].integer(p.first, kMaxScriptFrames - 1));
    }
    if (e.has("camera")) p.what.camera = camera(e["camera"]);
    if (e.has("resize")) {
      const JsonField r = e["resize"];
      if (r.size() != 2) r.fail("expected [width, height] in pixels");
      p.what.resize = std::array<int, 2>{int(r[0].integer(16, kMaxScriptWindow)), int(r[1].integer(16, kMaxScriptWindow))};
    }
    p.what.inputs = inputs(e);
    if (e.has("screenshot")) {
      const JsonField s = e["screenshot"];
      if (p.first != p.last) s.fail("a screenshot is one file: give it with \"frame\", not a range of frames");
      const std::string file = s.string();
      const std::string ext = image::lowerExtension(file);
      if (ext != ".png" && ext != ".exr") s.fail("expected a .png or .exr file name, got \"" + file + "\"");
      p.what.screenshots.push_back(file);
    }
    if (!p.what.camera && !p.what.resize && p.what.inputs.empty() && p.what.screenshots.empty())
      e.fail("does nothing: expected one of keys, orbit, pan, zoom, light, camera, resize, screenshot");
    lastFrame = std::max(lastFrame, p.last);
    placed.push_back(std::move(p));
  }
  int frames = lastFrame + 1;
  if (root.has("frames")) {
    frames = int(root["frames"].integer(1, kMaxScriptFrames));
    if (frames <= lastFrame)
      root["frames"].fail("the run lasts " + std::to_string(frames) + " frames but an event is at frame " + std::to_string(lastFrame));
  }
  // Events of one frame apply in file order; a range repeats its event at every frame of it.
  script.frames.resize(size_t(frames));
  for (const Placed& p : placed)
    for (int f = p.first; f <= p.last; ++f) {
      ScriptFrame& to = script.frames[size_t(f)];
      if (p.what.camera) to.camera = p.what.camera;
      if (p.what.resize) to.resize = p.what.resize;
      to.inputs.insert(to.inputs.end(), p.what.inputs.begin(), p.what.inputs.end());
      to.screenshots.insert(to.screenshots.end(), p.what.screenshots.begin(), p.what.screenshots.end());
    }
  return script;
}

} // namespace btfx::scene
