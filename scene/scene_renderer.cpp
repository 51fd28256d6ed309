#include "scene/scene_renderer.h"

#include "acquire/mesh_io.h"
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
      target_(device, uint32_t(scene.width), uint32_t(scene.height)), frames_(device, 1) {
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
        s.model = std::make_unique<format::Model>(format::readModel(path).take());
        s.textures = std::make_unique<engine::ModelTextureSource>(device, *s.model);
      }
      sourcePaths_.push_back(path);
    }
    BtfObject object{&o, it->second.textures.get(), {}, {}};
    if (!o.deformedMesh.empty()) object.deformedMesh = readDeformedPositions(o.deformedMesh, object.source->mesh());
    const bool deformed = !object.deformedMesh.empty() || o.twistDegPerUnit.animated() || o.twistDegPerUnit.at(0) != 0;
    for (size_t l = 0; l < scene_.lights.size(); ++l) {
      auto pass = std::make_unique<engine::BtfModelPass>(device, *object.source, options.path,
                                                         engine::cacheSlotsFor(*object.source, deformed));
      if (!object.deformedMesh.empty()) pass->setPositions(object.deformedMesh);
      object.passes.push_back(std::move(pass));
    }
    objects_.push_back(std::move(object));
  }
  for (const MeshObjectDesc& m : scene_.meshes) meshes_.push_back({&m, std::make_unique<engine::PbrMeshPass>(device, loadMesh(m))});
}

SceneRenderer::~SceneRenderer() { frames_.wait(); }

size_t SceneRenderer::btfPolygons() const {
  size_t n = 0;
  for (const BtfObject& o : objects_) n += o.source->mesh().triangleCount();
  return n;
}

image::ImageData SceneRenderer::render(double t, SceneFrameStats* stats) {
  const engine::Camera camera = camera_->at(t, scene_.width, scene_.height);
  engine::PbrLighting lighting;
  lighting.worldToClip = camera.viewProjection();
  lighting.cameraPosition = glm::vec3(camera.position());
  lighting.ambient = glm::vec3(scene_.ambient);
  for (const LightDesc& l : scene_.lights) lighting.lights.push_back({glm::vec3(l.directionAt(t)), glm::vec3(l.radianceAt(t))});

  engine::Frame& frame = frames_.begin();
  // Conditions and compute work first, outside the rendering: one plan per (object, light).
  std::vector<std::unique_ptr<engine::ViewFrame>> views;
  for (BtfObject& o : objects_) {
    const double twist = o.desc->twistDegPerUnit.at(t);
    std::vector<float> positions = o.deformedMesh;
    if (twist != 0) positions = engine::twistPositions(o.source->mesh().positions, twist);
    for (size_t l = 0; l < scene_.lights.size(); ++l) {
      engine::BtfView view = viewOf(*o.desc, camera, scene_.lights[l].directionAt(t), t);
      view.deformedPositions = positions;
      if (twist != 0 || o.desc->twistDegPerUnit.animated()) o.passes[l]->setPositions(positions.empty() ? o.source->mesh().positions : positions);
      views.push_back(std::make_unique<engine::ViewFrame>(*o.source, view));
      const engine::FrameStats s = o.passes[l]->prepare(frame, views.back()->conditions);
      if (stats) stats->texturesUsed += s.texturesUsed, stats->texturesDecoded += s.texturesDecoded;
    }
  }
  target_.begin(frame.cmd(), scene_.background);
  for (const MeshObject& m : meshes_) {
    const engine::PbrMaterial material{glm::vec3(m.desc->material.baseColor), float(m.desc->material.roughness),
                                       float(m.desc->material.metallic)};
    m.pass->draw(frame, lighting, glm::mat4(m.desc->transform.at(t)), material);
  }
  size_t v = 0;
  for (BtfObject& o : objects_)
    for (size_t l = 0; l < scene_.lights.size(); ++l, ++v)
      o.passes[l]->draw(frame, views[v]->objectToClip, {options_.alpha, lighting.lights[l].radiance, l > 0});
  target_.end(frame.cmd());
  const engine::Readback readback = target_.recordReadback(frame);
  frames_.submit();
  frames_.wait();
  return readback.image();
}

} // namespace btfx::scene
