#include "scene/scene_renderer.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <span>

#include <glm/gtc/type_ptr.hpp>

#include "acquire/mesh_io.h"
#include "acquire/mesh_metrics.h"
#include "engine/render/btf_view.h"
#include "engine/render/database_source.h"
#include "engine/render/deformation.h"
#include "engine/vk/device.h"
#include "scene/mesh_assets.h"

namespace btfx::scene {
namespace {

// The vertex positions of a deformed copy of the model's mesh read from a file, which must have the
// model's topology: the same vertex count and the same triangles, corner for corner.
std::vector<float> readDeformedPositions(const std::filesystem::path& path, const format::Mesh& model) {
  const capture::Mesh mesh = acquire::readMesh(path).take();
  const std::string file = path.string();
  if (mesh.positions.size() != model.vertexCount())
    throw Failure(inputError(file, "vertex", std::to_string(mesh.positions.size()) + " vertices, the model has " +
                                                 std::to_string(model.vertexCount()) + ": not the model's topology"));
  if (mesh.triangles.size() != model.triangleCount())
    throw Failure(inputError(file, "face", std::to_string(mesh.triangles.size()) + " triangles, the model has " +
                                               std::to_string(model.triangleCount()) + ": not the model's topology"));
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (size_t c = 0; c < 3; ++c)
      if (mesh.triangles[t][c] != model.indices[t * 3 + c])
        throw Failure(inputError(file, "face " + std::to_string(t), "its vertices differ from the model's triangle " +
                                                                        std::to_string(t) + ": not the model's topology"));
  std::vector<float> positions;
  positions.reserve(mesh.positions.size() * 3);
  for (const capture::Vec3& p : mesh.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
  return positions;
}

// Whether `mesh`'s triangles at `positions` (x y z per vertex) are closed, 2-manifold and wound outward
// (as acquisition makes meshes): then the faces turned from a light never hold the nearest surface, and
// a shadow map can cull them.
bool closedOutward(const format::Mesh& mesh, std::span<const float> positions) {
  capture::Mesh m;
  m.positions.reserve(positions.size() / 3);
  for (size_t i = 0; i + 2 < positions.size(); i += 3) m.positions.push_back({positions[i], positions[i + 1], positions[i + 2]});
  m.triangles.reserve(mesh.triangleCount());
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) m.triangles.push_back({mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]});
  return acquire::checkTopology(m).ok();
}

// The largest factor by which `m` scales lengths.
double scaleOf(const glm::dmat4& m) {
  return std::max({glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])), glm::length(glm::dvec3(m[2]))});
}

engine::Deformation deformationAt(const BtfObjectDesc& o, double t) {
  return {o.squash.at(t), o.bendDegPerUnit.at(t), o.twistDegPerUnit.at(t)};
}

engine::BtfView viewOf(const BtfObjectDesc& o, const engine::Camera& camera, const glm::dvec3& light, double t) {
  engine::BtfView v;
  v.camera = camera;
  v.turntableDegrees = o.turntableDeg.at(t);
  v.placement = o.transform.at(t);
  v.lightDirection = light;
  v.viewElevationStart = o.viewElevationStart;
  v.lightElevationStart = o.lightElevationStart;
  return v;
}

template <typename Bounds>
Bounds boundsOf(std::span<const float> positions) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (size_t i = 0; i + 2 < positions.size(); i += 3) {
    const glm::dvec3 p(positions[i], positions[i + 1], positions[i + 2]);
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  Bounds b;
  if (positions.empty()) return b;
  b.centre = 0.5 * (lo + hi);
  b.radius = 0.5 * glm::length(hi - lo);
  b.halfExtent = 0.5 * (hi - lo);
  return b;
}

} // namespace

engine::BtfView firstObjectView(const Scene& scene, double t) {
  if (scene.objects.empty() || scene.lights.empty())
    throw Failure(inputError(scene.file.string(), "objects", "expected a captured object and a light"));
  engine::BtfView v = viewOf(scene.objects[0], scene.cameras[0].at(t, scene.width, scene.height), scene.lights[0].directionAt(t), t);
  v.background = scene.background;
  return v;
}

SceneRenderer::SceneRenderer(const engine::Device& device, const Scene& scene, const RenderOptions& options)
    : device_(&device), scene_(scene), options_(options), camera_(&scene_.cameras.front()),
      target_(device, uint32_t(scene.width), uint32_t(scene.height), options.depth, options.colorFormat), timer_(device, 5), frames_(device, 1) {
  const std::string file = scene_.file.string();
  if (!options.camera.empty()) {
    camera_ = scene_.camera(options.camera);
    if (!camera_) {
      std::string names;
      for (const CameraDesc& c : scene_.cameras) names += " " + c.name;
      throw Failure(inputError(file, "cameras", "no camera named \"" + options.camera + "\"; the scene has:" + names));
    }
  }
  if (!options.model.empty() || !options.database.empty()) {
    if (scene_.objects.size() != 1)
      throw Failure(inputError(file, "objects", "--model and --database replace the source of a scene's one captured object; this scene has " +
                                                    std::to_string(scene_.objects.size())));
    scene_.objects[0].model = options.model;
    scene_.objects[0].database = options.database;
  }
  if (!scene_.objects.empty() && scene_.lights.empty())
    throw Failure(inputError(file, "lights", "a captured object needs at least one light (its textures are its light's lookups)"));
  if (scene_.lights.size() > BTFX_MAX_LIGHTS)
    throw Failure(inputError(file, "lights", std::to_string(scene_.lights.size()) + " lights; at most " +
                                                 std::to_string(BTFX_MAX_LIGHTS) + " are drawn"));
  if (options.transparent) scene_.background[3] = 0.0f;
  makeBackground();

  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    const BtfObjectDesc& o = scene_.objects[i];
    const bool database = !o.database.empty();
    const std::filesystem::path path = database ? o.database : o.model;
    if (path.empty())
      throw Failure(inputError(file, "model", "missing field (or give --model or --database)"));
    if (database && options.path == engine::RenderPath::Factored)
      throw Failure(inputError(path.string(), "", "a raw database has no factors: the factored path needs a compressed model"));
    auto [it, added] = sourcesByPath_.try_emplace(path);
    if (added) {
      Source& s = it->second;
      if (database) {
        s.textures = std::make_unique<engine::DatabaseTextureSource>(path);
      } else {
        auto textures = std::make_unique<engine::ModelTextureSource>(device, format::ModelFile::open(path).take());
        s.model = textures->file();
        s.textures = std::move(textures);
      }
      sourcePaths_.push_back(path);
    }
    BtfObject object{&o, {}, it->second.textures.get(), {}, {}};
    object.bounds = boundsOf<Bounds>(object.source->mesh().positions);
    if (!o.deformedMesh.empty()) {
      object.deformedMesh = readDeformedPositions(o.deformedMesh, object.source->mesh());
      object.bounds = boundsOf<Bounds>(object.deformedMesh); // what is drawn
    }
    object.closed = closedOutward(object.source->mesh(), object.deformedMesh.empty() ? object.source->mesh().positions : object.deformedMesh);
    const bool deformed = !object.deformedMesh.empty() || o.analyticDeformation();
    for (size_t l = 0; l < scene_.lights.size(); ++l) {
      auto pass = std::make_unique<engine::BtfModelPass>(device, *object.source, options.path,
                                                         engine::cacheSlotsFor(*object.source, deformed), options.colorFormat);
      if (!object.deformedMesh.empty()) pass->setPositions(object.deformedMesh);
      pass->setPrefetch({.enabled = options.prefetch});
      object.passes.push_back(std::move(pass));
    }
    objects_.push_back(std::move(object));
  }
  for (const MeshObjectDesc& m : scene_.meshes) {
    const MeshAsset asset = loadMesh(m);
    meshes_.push_back({&m, boundsOf<Bounds>(asset.mesh().positions), asset.material,
                       std::make_unique<engine::PbrMeshPass>(device, asset.levels, asset.closed, uint32_t(scene_.lights.size()),
                                                             options.colorFormat, asset.baseColorTexture ? &*asset.baseColorTexture : nullptr),
                       asset.convex});
  }
  // Shadow maps where something can receive a foreign shadow: a mesh, or a second captured object.
  uint32_t shadowed = 0;
  for (const LightDesc& l : scene_.lights) {
    const bool casts = l.shadows && (!meshes_.empty() || objects_.size() > 1);
    shadowSlot_.push_back(casts ? shadowed++ : BTFX_NO_SHADOW);
  }
  if (shadowed > 0) {
    if (objects_.size() + 1 > engine::ShadowAtlas::kMaxCasterId)
      throw Failure(runtimeError("the scene has " + std::to_string(objects_.size()) + " captured objects; shadow maps tell " +
                                 std::to_string(engine::ShadowAtlas::kMaxCasterId - 1) + " apart"));
    atlas_ = std::make_unique<engine::ShadowAtlas>(device, uint32_t(scene_.shadowMapSize), shadowed);
    casters_ = std::make_unique<engine::ShadowCasterPass>(device);
  }
}

void SceneRenderer::makeBackground() {
  background_.reset();
  if (scene_.backgroundImage.empty() || options_.transparent) return; // --transparent leaves it out, for compositing
  const image::ImageData pixels = image::resizeImage(image::readImage(scene_.backgroundImage), scene_.width, scene_.height);
  const std::vector<std::byte> texels = engine::RenderTarget::encodePixels(pixels, options_.colorFormat);
  background_ = std::make_unique<engine::Buffer>(*device_, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, engine::MemoryUse::Upload);
  background_->write(texels.data(), texels.size());
}

void SceneRenderer::resize(int width, int height) {
  if (width == scene_.width && height == scene_.height) return;
  frames_.wait(); // render()'s own frames (the caller's are the caller's to wait for)
  scene_.width = width, scene_.height = height;
  target_ = engine::RenderTarget(*device_, uint32_t(width), uint32_t(height), options_.depth, options_.colorFormat);
  makeBackground();
}

SceneRenderer::CacheFill SceneRenderer::cacheFill() const {
  CacheFill fill;
  for (const BtfObject& o : objects_)
    for (const auto& pass : o.passes) fill.textures += pass->cachedTextures(), fill.slots += pass->cacheSlots();
  return fill;
}

SceneRenderer::SourceSummary SceneRenderer::sourceSummary() const {
  SourceSummary summary;
  size_t tensors = 0, terms = 0;
  std::set<format::Method> methods;
  for (const std::filesystem::path& path : sourcePaths_) {
    std::error_code ec;
    const uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec) summary.bytes += bytes;
    const Source& s = sourcesByPath_.at(path);
    if (!s.model) continue;
    ++summary.models;
    for (size_t i = 0; i < s.model->polygonCount() * s.model->info().channels; ++i) { // the colour tensors
      const format::EntryShape& t = s.model->shape(i);
      ++tensors;
      terms += t.terms; // Tucker: its texel basis size
      methods.insert(t.method);
    }
  }
  summary.meanTerms = tensors ? double(terms) / double(tensors) : 0.0;
  for (const format::Method m : methods) {
    if (!summary.methods.empty()) summary.methods += '+';
    summary.methods += format::methodName(m);
  }
  return summary;
}

SceneRenderer::Bounds SceneRenderer::boundsAt(const BtfObject& o, double t) const {
  const engine::Deformation d = deformationAt(*o.desc, t);
  if (d.identity()) return o.bounds;
  if (o.deformedBoundsTime != t) { // it moves with its shape
    o.deformedBounds = boundsOf<Bounds>(engine::deformPositions(o.source->mesh().positions, d));
    o.deformedBoundsTime = t;
  }
  return o.deformedBounds;
}

SceneRenderer::Bounds SceneRenderer::sceneBounds(double t) const {
  std::vector<Bounds> world;
  const auto place = [&](const Bounds& b, const glm::dmat4& m) {
    world.push_back({glm::dvec3(m * glm::dvec4(b.centre, 1.0)), b.radius * scaleOf(m)});
  };
  for (const BtfObject& o : objects_) place(boundsAt(o, t), o.desc->objectToWorld(t));
  for (const MeshObject& m : meshes_) place(m.bounds, m.desc->transform.at(t));
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const Bounds& b : world) lo = glm::min(lo, b.centre - b.radius), hi = glm::max(hi, b.centre + b.radius);
  Bounds all{0.5 * (lo + hi), 0.0};
  for (const Bounds& b : world) all.radius = std::max(all.radius, glm::length(b.centre - all.centre) + b.radius);
  all.radius = std::max(all.radius, 1e-6);
  return all;
}

SceneRenderer::~SceneRenderer() { frames_.wait(); }

size_t SceneRenderer::btfPolygons() const {
  size_t n = 0;
  for (const BtfObject& o : objects_) n += o.source->mesh().triangleCount();
  return n;
}

image::ImageData SceneRenderer::render(double t, SceneFrameStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  engine::Frame& frame = frames_.begin();
  const engine::Camera camera = cameraAt(t);
  record(frame, t, camera, stats, stats != nullptr);
  const engine::Readback readback = target_.recordReadback(frame);
  const auto recorded = std::chrono::steady_clock::now();
  frames_.submit();
  frames_.wait();
  image::ImageData image = readback.image();
  for (float& d : image.depth) d = float(camera.depthFromBuffer(d)); // the buffer's 0..1 to camera-space depth
  if (stats) {
    const std::vector<double> gpu = timer_.intervalsMs();
    stats->planMs = std::chrono::duration<double, std::milli>(recorded - t0).count();
    stats->decodeMs = gpu[0], stats->shadowMs = gpu[1], stats->meshMs = gpu[2], stats->btfMs = gpu[3];
    stats->frameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return image;
}

void SceneRenderer::setPrefetch(bool prefetch) {
  options_.prefetch = prefetch;
  for (BtfObject& o : objects_)
    for (auto& pass : o.passes) pass->setPrefetch({.enabled = prefetch});
}

std::vector<std::array<glm::dvec3, 8>> SceneRenderer::receiverCorners(double t) const {
  std::vector<std::array<glm::dvec3, 8>> all;
  const auto place = [&](const Bounds& b, const glm::dmat4& m) {
    std::array<glm::dvec3, 8> c;
    for (int k = 0; k < 8; ++k) {
      const glm::dvec3 sign(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
      c[size_t(k)] = glm::dvec3(m * glm::dvec4(b.centre + sign * b.halfExtent, 1.0));
    }
    all.push_back(c);
  };
  for (const BtfObject& o : objects_) place(boundsAt(o, t), o.desc->objectToWorld(t));
  for (const MeshObject& m : meshes_) place(m.bounds, m.desc->transform.at(t));
  return all;
}

bool SceneRenderer::mayShadow(size_t i, const glm::dvec3& towardLight, double t, const std::vector<std::array<glm::dvec3, 8>>& corners) const {
  const MeshObject& mesh = meshes_[i];
  if (!mesh.convex) return true; // it may shadow itself
  const glm::dmat4 m = mesh.desc->transform.at(t);
  const glm::dvec3 l = glm::normalize(towardLight);
  const double slack = 1e-6 * std::max(mesh.bounds.radius * scaleOf(m), 1e-12); // rounding, not geometry
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      glm::dvec3 local(0.0);
      local[axis] = side;
      const glm::dvec3 normal = glm::normalize(glm::dmat3(m) * local);
      if (glm::dot(normal, l) <= 0) continue; // the face is turned from the light
      glm::dvec3 onFace = mesh.bounds.centre;
      onFace[axis] += side * mesh.bounds.halfExtent[axis];
      const glm::dvec3 p(m * glm::dvec4(onFace, 1.0));
      bool separates = true;
      for (size_t r = 0; r < corners.size() && separates; ++r)
        if (r != objects_.size() + i)
          for (const glm::dvec3& q : corners[r]) separates = separates && glm::dot(normal, q - p) >= -slack;
      if (separates) return false;
    }
  return true;
}

std::vector<double> SceneRenderer::shadowKey(double t, size_t light, const Bounds& bounds) const {
  std::vector<double> key;
  const auto add = [&key](const auto& v) { key.insert(key.end(), glm::value_ptr(v), glm::value_ptr(v) + sizeof(v) / sizeof(double)); };
  add(scene_.lights[light].directionAt(t));
  add(bounds.centre);
  key.push_back(bounds.radius);
  for (const BtfObject& o : objects_) {
    add(o.desc->objectToWorld(t));
    const engine::Deformation d = deformationAt(*o.desc, t);
    key.insert(key.end(), {d.squash, d.bendDegPerUnit, d.twistDegPerUnit});
  }
  for (const MeshObject& m : meshes_) add(m.desc->transform.at(t));
  return key;
}

void SceneRenderer::record(engine::Frame& frame, double t, const engine::Camera& camera, SceneFrameStats* stats, bool timed) {
  const auto t0 = std::chrono::steady_clock::now();
  engine::PbrLighting lighting;
  lighting.worldToClip = camera.viewProjection();
  lighting.cameraPosition = glm::vec3(camera.position());
  lighting.ambient = glm::vec3(scene_.ambient);
  for (const LightDesc& l : scene_.lights) lighting.lights.push_back({glm::vec3(l.directionAt(t)), glm::vec3(l.radianceAt(t))});

  const auto mark = [&](uint32_t i) {
    if (timed) timer_.mark(frame.cmd(), i);
  };
  if (timed) timer_.reset(frame.cmd());
  mark(0);
  // Conditions and compute work first, outside the rendering: one plan per (object, light).
  std::vector<std::unique_ptr<engine::ViewFrame>> views;
  for (BtfObject& o : objects_) {
    const engine::Deformation deformation = deformationAt(*o.desc, t);
    std::vector<float> positions = o.deformedMesh;
    if (!deformation.identity()) positions = engine::deformPositions(o.source->mesh().positions, deformation);
    for (size_t l = 0; l < scene_.lights.size(); ++l) {
      engine::BtfView view = viewOf(*o.desc, camera, scene_.lights[l].directionAt(t), t);
      view.deformedPositions = positions;
      if (o.desc->analyticDeformation()) o.passes[l]->setPositions(positions.empty() ? o.source->mesh().positions : positions);
      views.push_back(std::make_unique<engine::ViewFrame>(*o.source, view));
      const engine::FrameStats s = o.passes[l]->prepare(frame, views.back()->conditions);
      if (stats) stats->texturesUsed += s.texturesUsed, stats->texturesDecoded += s.texturesDecoded;
    }
  }
  mark(1);
  // Shadow maps: every object and mesh from each shadowed light. Caster ids: objects 1.., then one for all meshes.
  std::vector<glm::mat4> lightClip(scene_.lights.size(), glm::mat4(1.0f));
  if (atlas_) {
    const Bounds bounds = sceneBounds(t);
    atlas_->beginFrame(frame.cmd());
    shadowKeys_.resize(scene_.lights.size());
    for (size_t l = 0; l < scene_.lights.size(); ++l) {
      if (shadowSlot_[l] == BTFX_NO_SHADOW) continue;
      lightClip[l] = glm::mat4(engine::ShadowAtlas::lightViewProjection(scene_.lights[l].directionAt(t), bounds.centre, bounds.radius));
      // The atlas keeps a map across frames: one whose light and casters have not moved is not drawn again
      // (frames in flight only read it; the last frame that drew it made its copy visible to later reads).
      std::vector<double> key = shadowKey(t, l, bounds);
      if (key != shadowKeys_[l]) {
        shadowKeys_[l] = std::move(key);
        ++shadowMapsDrawn_;
        // Only the part of the map that receivers can look up is cleared, drawn and copied.
        const std::vector<std::array<glm::dvec3, 8>> corners = receiverCorners(t);
        std::vector<glm::dvec2> footprint;
        for (const auto& box : corners)
          for (const glm::dvec3& q : box) footprint.push_back(glm::dvec2(glm::dmat4(lightClip[l]) * glm::dvec4(q, 1.0)));
        const VkRect2D area = atlas_->receiverArea(footprint);
        atlas_->beginMap(frame.cmd(), &area);
        for (size_t i = 0; i < objects_.size(); ++i)
          objects_[i].passes[0]->castShadow(frame, *casters_, lightClip[l] * glm::mat4(objects_[i].desc->objectToWorld(t)), uint32_t(1 + i),
                                            objects_[i].closed);
        for (size_t i = 0; i < meshes_.size(); ++i) {
          if (!mayShadow(i, scene_.lights[l].directionAt(t), t, corners)) { // it would only be drawn over
            ++shadowCastersSkipped_;
            continue;
          }
          // The level of detail whose chord error stays within a map texel.
          const glm::dmat4 m = meshes_[i].desc->transform.at(t);
          const size_t level = meshes_[i].pass->levelFor(double(atlas_->size()) / (2.0 * bounds.radius) * scaleOf(m));
          meshes_[i].pass->castShadow(frame.cmd(), *casters_, lightClip[l] * glm::mat4(m), uint32_t(1 + objects_.size()),
                                      level); // meshes receive every shadow: one id serves them all
        }
        atlas_->endMap(frame.cmd(), shadowSlot_[l], &area);
      }
      const float floor = float(1.0 - scene_.lights[l].shadowStrength);
      const float texel = float(2.0 * bounds.radius / atlas_->size());
      lighting.lights[l].shadow = atlas_->lookup(lightClip[l], shadowSlot_[l], BTFX_SELF_NONE, floor, 1.5f * texel);
    }
    atlas_->endFrame(frame.cmd());
    lighting.shadowAtlas = atlas_->view();
  }

  mark(2);
  if (background_) target_.begin(frame.cmd(), *background_);
  else target_.begin(frame.cmd(), scene_.background);
  // Nearest first, by the centres of their bounds: llvmpipe tests depth before it shades, so what a
  // nearer mesh hides behind it is not shaded (the ball and the ring on the table: 0.02-0.03 of the frame).
  std::vector<std::pair<double, const MeshObject*>> order;
  for (const MeshObject& m : meshes_)
    order.emplace_back(glm::length(glm::dvec3(m.desc->transform.at(t) * glm::dvec4(m.bounds.centre, 1.0)) - camera.position()), &m);
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, m] : order) {
    const engine::PbrMaterial material{glm::vec3(m->material.baseColor), float(m->material.roughness), float(m->material.metallic)};
    // The level of detail whose chord error stays within a pixel at the mesh's nearest point.
    const glm::dmat4 toWorld = m->desc->transform.at(t);
    const double scale = scaleOf(toWorld);
    const double nearest = std::max(distance - m->bounds.radius * scale, camera.nearPlane);
    m->pass->draw(frame, lighting, glm::mat4(toWorld), material, m->pass->levelFor(std::max(camera.fx, camera.fy) * scale / nearest));
  }
  mark(3);
  size_t v = 0;
  for (size_t i = 0; i < objects_.size(); ++i) {
    const BtfObject& o = objects_[i];
    const glm::mat4 objectToWorld(o.desc->objectToWorld(t));
    for (size_t l = 0; l < scene_.lights.size(); ++l, ++v) {
      engine::BtfModelPass::DrawOptions draw{options_.alpha, lighting.lights[l].radiance, l > 0, std::nullopt, {}};
      if (atlas_ && shadowSlot_[l] != BTFX_NO_SHADOW) {
        draw.shadow = atlas_->lookup(lightClip[l] * objectToWorld, shadowSlot_[l], uint32_t(1 + i),
                                     float(1.0 - scene_.lights[l].shadowStrength), 0.0f);
        draw.shadowAtlas = atlas_->view();
      }
      o.passes[l]->draw(frame, views[v]->objectToClip, draw);
    }
  }
  target_.end(frame.cmd());
  mark(4);
  if (stats) stats->planMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace btfx::scene
