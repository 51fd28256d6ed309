#include "scene/viewer.h"

#include <algorithm>
#include <cmath>

#include "engine/vk/device.h"
#include "scene/model_scene.h"

namespace btfx::scene {
namespace {

constexpr double kDegreesPerPixel = 0.3; // orbit and light drags: a 300-pixel drag turns 90 degrees
constexpr double kZoomPerStep = 0.9;     // distance factor per wheel step up

} // namespace

OrbitCamera OrbitCamera::from(const engine::Camera& c, const glm::dvec3& target) {
  OrbitCamera o;
  o.target = target;
  const glm::dvec3 d = c.position() - target;
  o.distance = std::max(glm::length(d), 1e-3);
  o.elevation = glm::degrees(std::asin(std::clamp(d.y / o.distance, -1.0, 1.0)));
  o.azimuth = glm::degrees(std::atan2(d.x, d.z));
  o.fovY = glm::degrees(2.0 * std::atan(0.5 * c.height / c.fy));
  return o;
}

engine::Camera OrbitCamera::camera(int width, int height) const {
  const double a = glm::radians(azimuth), e = glm::radians(elevation);
  const glm::dvec3 eye = target + distance * glm::dvec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
  engine::Camera c = engine::lookAtCamera(eye, target, {0, 1, 0}, fovY, width, height);
  c.nearPlane = std::max(1e-3, 0.01 * distance);
  c.farPlane = 100.0 * distance;
  return c;
}

Viewer::Viewer(const engine::Device& device, const Scene& scene, const RenderOptions& options, std::FILE* log)
    : device_(&device), scene_(scene), options_(options), log_(log),
      renderer_(std::make_unique<SceneRenderer>(device, scene, options)) {
  for (size_t i = 0; i < scene_.cameras.size(); ++i)
    if (scene_.cameras[i].name == options.camera) cameraIndex_ = i;
}

const char* Viewer::controls() {
  return "controls: left drag orbit, right drag pan, wheel zoom, shift + left drag moves the first light; space play/pause, "
         "right/left step a frame, c next scene camera, a alpha on/off, f decode/factored path, m next model (where the scene "
         "names several), p decoding ahead of the camera on/off, s screenshot, h this help, escape quit\n";
}

bool Viewer::handle(const engine::WindowInput& in, engine::FrameContext& frames) {
  const double frameStep = 1.0 / scene_.fps;
  for (const engine::Key k : in.keys) {
    switch (k) {
    case engine::Key::Space: playing_ = !playing_; break;
    case engine::Key::Right: playing_ = false, t_ += frameStep, advance(0); break; // advance(0): loops
    case engine::Key::Left: playing_ = false, t_ = std::max(0.0, t_ - frameStep); break;
    case engine::Key::C:
      cameraIndex_ = (cameraIndex_ + 1) % scene_.cameras.size();
      renderer_->setCamera(cameraIndex_);
      orbit_.reset();
      std::fprintf(log_, "camera %s\n", scene_.cameras[cameraIndex_].name.c_str());
      break;
    case engine::Key::A:
      renderer_->setAlpha(!renderer_->alpha());
      std::fprintf(log_, "alpha %s\n", renderer_->alpha() ? "on" : "off");
      break;
    case engine::Key::F: switchPath(frames); break;
    case engine::Key::M: switchModels(frames); break;
    case engine::Key::P:
      renderer_->setPrefetch(!renderer_->prefetch());
      std::fprintf(log_, "decoding ahead %s\n", renderer_->prefetch() ? "on" : "off");
      break;
    case engine::Key::S: {
      char name[64];
      std::snprintf(name, sizeof name, "btfx-view-%04zu.png", screenshots_++);
      screenshot(name, frames);
      break;
    }
    case engine::Key::H: std::fprintf(log_, "%s", controls()); break;
    case engine::Key::Escape: return false;
    }
  }
  const bool moved = in.dx != 0 || in.dy != 0;
  const bool lightDrag = in.left && in.shift;
  if (((in.left || in.right) && moved && !lightDrag) || in.scroll != 0)
    if (!orbit_) orbit_ = OrbitCamera::from(renderer_->cameraAt(t_), renderer_->focus(t_));
  if (orbit_) {
    if (in.left && !in.shift) {
      orbit_->azimuth -= kDegreesPerPixel * in.dx;
      orbit_->elevation = std::clamp(orbit_->elevation + kDegreesPerPixel * in.dy, -89.0, 89.0);
    }
    if (in.right) {
      const engine::Camera c = orbit_->camera(renderer_->width(), renderer_->height());
      const glm::dmat3 r(c.worldToCamera); // rows: right, down, forward
      const double perPixel = orbit_->distance / c.fy;
      orbit_->target -= perPixel * (in.dx * glm::dvec3(r[0][0], r[1][0], r[2][0]) + in.dy * glm::dvec3(r[0][1], r[1][1], r[2][1]));
    }
    orbit_->distance *= std::pow(kZoomPerStep, in.scroll);
  }
  if (lightDrag && moved) dragLight(in.dx, in.dy);
  return true;
}

void Viewer::dragLight(double dx, double dy) {
  if (scene_.lights.empty()) return;
  const glm::dvec3 d = lightDirection_ ? *lightDirection_ : glm::normalize(scene_.lights[0].directionAt(t_));
  const double az = glm::degrees(std::atan2(d.x, d.z)) - kDegreesPerPixel * dx;
  const double el = std::clamp(glm::degrees(std::asin(std::clamp(d.y, -1.0, 1.0))) + kDegreesPerPixel * dy, -89.0, 89.0);
  lightDirection_ = directionFromAngles(az, el);
  renderer_->setLightDirection(0, *lightDirection_);
}

void Viewer::switchPath(engine::FrameContext& frames) {
  frames.wait(); // the frames in flight draw with the renderer about to be replaced
  RenderOptions next = options_;
  next.path = options_.path == engine::RenderPath::Decode ? engine::RenderPath::Factored : engine::RenderPath::Decode;
  try {
    renderer_ = rebuild(next);
    options_ = next;
    std::fprintf(log_, "%s path\n", engine::renderPathName(options_.path));
  } catch (const Failure& f) {
    std::fprintf(log_, "cannot switch path: %s\n", f.error().describe().c_str());
  }
}

void Viewer::switchModels(engine::FrameContext& frames) {
  Scene next = scene_;
  std::string names;
  for (BtfObjectDesc& o : next.objects) {
    if (o.models.size() < 2) continue;
    const size_t i = size_t(std::find(o.models.begin(), o.models.end(), o.model) - o.models.begin());
    o.model = o.models[(i + 1) % o.models.size()];
    if (!names.empty()) names += ", ";
    names += o.name;
    names += ": ";
    names += o.model.filename().string();
  }
  if (names.empty()) {
    std::fprintf(log_, "one model an object: the scene names no others\n");
    return;
  }
  frames.wait(); // the frames in flight draw with the renderer about to be replaced
  std::swap(scene_, next);
  try {
    renderer_ = rebuild(options_);
    std::fprintf(log_, "models %s\n", names.c_str());
  } catch (const Failure& f) {
    std::swap(scene_, next);
    std::fprintf(log_, "cannot switch models: %s\n", f.error().describe().c_str());
  }
}

std::unique_ptr<SceneRenderer> Viewer::rebuild(const RenderOptions& options) const {
  auto renderer = std::make_unique<SceneRenderer>(*device_, scene_, options);
  renderer->setCamera(cameraIndex_);
  renderer->setAlpha(renderer_->alpha()); // the switches the new renderer keeps
  renderer->setPrefetch(renderer_->prefetch());
  renderer->resize(renderer_->width(), renderer_->height());
  if (lightDirection_) renderer->setLightDirection(0, *lightDirection_);
  return renderer;
}

void Viewer::frameModel() {
  frameModelScene(scene_, renderer_->focus(0), renderer_->extent(0));
  renderer_->replaceCamera(0, scene_.cameras[0]);
}

void Viewer::setCamera(const ScriptCamera& camera) {
  const engine::Camera c = engine::lookAtCamera(camera.eye, camera.target, {0, 1, 0}, camera.fovYDeg, renderer_->width(),
                                                renderer_->height());
  orbit_ = OrbitCamera::from(c, camera.target);
}

void Viewer::advance(double seconds) {
  if (playing_) t_ += seconds;
  if (scene_.length() > 0 && t_ > scene_.length()) t_ = std::fmod(t_, scene_.length()); // loops
}

void Viewer::resize(int width, int height, engine::FrameContext& frames) {
  if (width == renderer_->width() && height == renderer_->height()) return;
  // The frames in flight draw into the target about to be replaced. Resizes come one per user drag, not
  // per frame: waiting is simpler than keeping old targets alive on the frames' retire lists.
  frames.wait();
  renderer_->resize(width, height);
}

void Viewer::record(engine::Frame& frame) {
  const engine::Camera camera = orbit_ ? orbit_->camera(renderer_->width(), renderer_->height()) : renderer_->cameraAt(t_);
  stats_ = {};
  renderer_->record(frame, t_, camera, &stats_);
}

void Viewer::screenshot(const std::filesystem::path& path, engine::FrameContext& frames) {
  frames.wait();
  image::writeImage(path, renderer_->target().readback());
  std::fprintf(log_, "screenshot at %.3f s: %s\n", t_, path.string().c_str());
}

std::string Viewer::title(const std::string& name, double medianMs, double worstMs) const {
  const SceneRenderer::CacheFill fill = renderer_->cacheFill();
  const SceneRenderer::SourceSummary sources = renderer_->sourceSummary();
  char cache[64] = "no cache";
  if (fill.slots > 0) std::snprintf(cache, sizeof cache, "cache %zu/%zu textures", fill.textures, fill.slots);
  char terms[64] = "raw";
  if (sources.models > 0) std::snprintf(terms, sizeof terms, "%.1f terms %s", sources.meanTerms, sources.methods.c_str());
  char title[448];
  std::snprintf(title, sizeof title,
                "btfx view %s: %.1f ms (worst %.1f), %zu textures decoded, %s, %zu polygons, %.1f MB %s, %s path%s, t %.2f s%s",
                name.c_str(), medianMs, worstMs, stats_.texturesDecoded, cache, renderer_->btfPolygons(),
                double(sources.bytes) / 1e6, terms, engine::renderPathName(options_.path),
                renderer_->prefetch() ? "" : " (no decoding ahead)", t_, playing_ ? "" : " (paused)");
  return title;
}

} // namespace btfx::scene
