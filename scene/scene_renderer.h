#pragma once
// Renders a scene (scene.h) headless, frame by frame: every captured object and conventional mesh in one
// frame, sharing one depth buffer and the same lights. Models, databases and meshes are loaded once,
// when the renderer is made; each frame evaluates the animation at its time. A captured object under
// several lights is the sum of its per-light lookups (the BTF is linear in the light): one BTF pass per
// (object, light), the first drawn with the paper's alpha blend over what is behind, the others added.
// Meshes get the metallic-roughness material of engine/render/pbr_mesh_pass.h. Each light with shadows
// on gets a shadow map per frame (engine/render/shadow_map.h) over a sphere that holds every object and
// mesh at that time: captured objects cast shadows on meshes and on each other, meshes on everything;
// a captured object ignores its own (its textures hold them).
#include <array>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/render/btf_model_pass.h"
#include "engine/render/btf_view.h"
#include "engine/render/pbr_mesh_pass.h"
#include "engine/render/shadow_map.h"
#include "engine/render/texture_source.h"
#include "engine/vk/frame_context.h"
#include "engine/vk/gpu_timer.h"
#include "engine/vk/render_target.h"
#include "format/model_file.h"
#include "format/model_format.h"
#include "image/image_data.h"
#include "scene/scene.h"

namespace btfx::scene {

struct RenderOptions {
  engine::RenderPath path = engine::RenderPath::Decode;
  bool alpha = true;             // the paper's alpha blend at captured silhouettes
  bool prefetch = true;          // decode path: decode ahead of a moving camera (engine/render/decode_prefetch.h)
  std::string camera;            // a camera's name; empty: the scene's first
  // Replace the source of the scene's one captured object (a version 1 scene names none): a
  // compressed model, or a raw database (decode path only).
  std::filesystem::path model, database;
  bool transparent = false;      // background alpha 0
  bool depth = false;            // render() also reads the depth back: ImageData::depth, EXR's Z channel
  // The target's colour format: RGBA32F (files, measurements), or a window's 8-bit sRGB format, which a
  // viewer copies to its swapchain as it is (engine/vk/render_target.h). render() returns linear floats
  // either way; from an 8-bit target they hold its codes (each light's draw rounds to them).
  VkFormat colorFormat = engine::RenderTarget::kColorFormat;
};

// What one frame asked of the captured objects' passes, and where its time went: CPU planning and
// recording, then the GPU's passes (timestamps; 0 where the device has none), then the whole frame.
struct SceneFrameStats {
  size_t texturesUsed = 0, texturesDecoded = 0;
  double planMs = 0;                                    // conditions, frame plans, recording (CPU)
  double decodeMs = 0, shadowMs = 0, meshMs = 0, btfMs = 0; // GPU: BTF decode/coefficients, shadow maps, mesh draws, BTF draws
  double frameMs = 0;                                   // planning to readback
};

class SceneRenderer {
public:
  // Failure(Input) naming the file and key for what cannot be loaded (a model, a mesh, a camera name).
  SceneRenderer(const engine::Device& device, const Scene& scene, const RenderOptions& options);
  ~SceneRenderer();

  // The frame at time t (seconds), linear RGBA.
  image::ImageData render(double t, SceneFrameStats* stats = nullptr);
  // Records the frame at time t, seen by `camera` (cameraAt(t), or a viewer's), into target(), in a
  // frame of the caller's FrameContext (frames may be in flight): planning, decoding, shadow maps and
  // drawing; no readback. stats gets the counts and planning time; `timed` also records GPU
  // timestamps, which only render() reads (a viewer's frames reuse the timer before it could).
  void record(engine::Frame& frame, double t, const engine::Camera& camera, SceneFrameStats* stats = nullptr, bool timed = false);
  engine::Camera cameraAt(double t) const { return camera_->at(t, scene_.width, scene_.height); }
  engine::RenderTarget& target() { return target_; }
  // Which scene camera cameraAt() follows (by index into the scene's cameras), and the paper's alpha.
  void setCamera(size_t index) { camera_ = &scene_.cameras.at(index); }
  // Replaces the description of camera `index` (a viewer framing a bare model: scene/model_scene.h).
  void replaceCamera(size_t index, const CameraDesc& camera) { scene_.cameras.at(index) = camera; }
  void setAlpha(bool alpha) { options_.alpha = alpha; }
  bool alpha() const { return options_.alpha; }
  // Decoding ahead of a moving camera, for every captured object's passes (the picture does not change).
  void setPrefetch(bool prefetch);
  bool prefetch() const { return options_.prefetch; }
  const Scene& scene() const { return scene_; }
  // Shadow maps drawn so far; a map is kept while its light and every caster stay where they were.
  size_t shadowMapsDrawn() const { return shadowMapsDrawn_; }
  // Mesh draws left out of shadow maps so far: convex meshes no receiver lies behind (mayShadow).
  size_t shadowCastersSkipped() const { return shadowCastersSkipped_; }
  // The centre of the sphere that holds everything at time t: what a viewer's camera orbits.
  glm::dvec3 focus(double t) const { return sceneBounds(t).centre; }
  double extent(double t) const { return sceneBounds(t).radius; }
  // Holds light `index` at `direction` (toward the light, world frame) from now on (a viewer's drag).
  void setLightDirection(size_t index, const glm::dvec3& direction) { scene_.lights.at(index).direction = Track<glm::dvec3>(direction); }

  int width() const { return scene_.width; }
  int height() const { return scene_.height; }
  // Renders at width x height from now on (a viewer's window was resized): a new target, the background
  // image stretched anew, the scene's cameras evaluated at the new size (a calibrated camera keeps its K,
  // as `btfx render --size` does). The old target is destroyed at once, so no frame of a caller's
  // FrameContext may still be in flight (FrameContext::wait() first).
  void resize(int width, int height);
  size_t btfPolygons() const; // triangles of every captured object, summed
  // The decode path's texture caches, every (object, light) pass summed: textures held and slots.
  struct CacheFill {
    size_t textures = 0, slots = 0;
  };
  CacheFill cacheFill() const;
  // The captured objects' sources: file bytes summed, and the mean terms per colour tensor of the
  // compressed models among them (Tucker: its texel basis size, as `btfx inspect` counts).
  struct SourceSummary {
    uintmax_t bytes = 0;
    size_t models = 0;    // compressed models among the sources (the others are raw databases)
    double meanTerms = 0; // over the models' colour tensors
    std::string methods;  // the models' methods (format::methodName), each once, "+" between
  };
  SourceSummary sourceSummary() const;
  const std::vector<std::filesystem::path>& sources() const { return sourcePaths_; }

private:
  struct Source {
    const format::ModelFile* model = nullptr; // a compressed model's file (the texture source owns it)
    std::unique_ptr<engine::TextureSource> textures;
  };
  // A sphere that holds an object or a mesh, in its own frame: the centre and half the diagonal of its
  // axis-aligned box, whose half extents it keeps.
  struct Bounds {
    glm::dvec3 centre{0.0};
    double radius = 0;
    glm::dvec3 halfExtent{0.0};
  };
  struct BtfObject {
    const BtfObjectDesc* desc;
    Bounds bounds;
    engine::TextureSource* source;
    std::vector<std::unique_ptr<engine::BtfModelPass>> passes; // one per light
    std::vector<float> deformedMesh;                           // from deformed_mesh; empty: none
    bool closed = false; // its mesh is closed, 2-manifold and wound outward: it casts with back faces culled
    // boundsAt's last deformed bounds and their time: a frame asks for them several times (the scene's
    // sphere, each shadow map's receivers), and deforming the mesh is the cost.
    mutable double deformedBoundsTime = std::numeric_limits<double>::quiet_NaN();
    mutable Bounds deformedBounds;
  };
  struct MeshObject {
    const MeshObjectDesc* desc;
    Bounds bounds;
    MaterialDesc material;
    std::unique_ptr<engine::PbrMeshPass> pass;
    bool convex = false; // a box, sphere or plane: it shadows nothing of itself
  };

  const engine::Device* device_;
  Scene scene_;
  RenderOptions options_;
  const CameraDesc* camera_;
  std::map<std::filesystem::path, Source> sourcesByPath_;
  std::vector<std::filesystem::path> sourcePaths_;
  std::vector<BtfObject> objects_;
  std::vector<MeshObject> meshes_;
  std::unique_ptr<engine::ShadowAtlas> atlas_; // null: no light casts shadows
  std::unique_ptr<engine::ShadowCasterPass> casters_;
  std::vector<uint32_t> shadowSlot_;           // per light: its map in the atlas, or BTFX_NO_SHADOW
  // Per light: what its map was last drawn from (shadowKey); a frame with the same key keeps the map.
  std::vector<std::vector<double>> shadowKeys_;
  size_t shadowMapsDrawn_ = 0, shadowCastersSkipped_ = 0;
  // Everything a light's shadow map depends on at time t: its direction, the scene bounds, every caster's
  // transform and analytic deformation.
  std::vector<double> shadowKey(double t, size_t light, const Bounds& bounds) const;
  engine::RenderTarget target_;
  std::unique_ptr<engine::Buffer> background_; // the background image at the frame's size; null: the colour
  engine::GpuTimer timer_; // marks: start, decoded, shadows, meshes, captured objects
  engine::FrameContext frames_; // last: destroyed first, so no frame outlives what it records with

  // The background image stretched to the frame's size, or none (a colour, or --transparent).
  void makeBackground();
  // The sphere that holds every object and mesh at time t, world frame.
  Bounds sceneBounds(double t) const;
  // A captured object's bounds at time t, in its own frame, as it is drawn then (deformed).
  Bounds boundsAt(const BtfObject& o, double t) const;
  // The corners of every receiver's box in the world at time t: captured objects (deformed as they are
  // then), then meshes.
  std::vector<std::array<glm::dvec3, 8>> receiverCorners(double t) const;
  // Whether mesh `i` may shadow anything under a light from `towardLight`: false where it is convex and
  // one of its box's faces turned to the light has every other receiver's box on its outer side (a ray
  // from there toward the light never crosses back; the table under the objects it carries).
  bool mayShadow(size_t i, const glm::dvec3& towardLight, double t, const std::vector<std::array<glm::dvec3, 8>>& corners) const;
};

// The view of a version 1 scene's object (or any scene's first object under its first light) at time t:
// what bench fidelity renders truth views with.
engine::BtfView firstObjectView(const Scene& scene, double t);

} // namespace btfx::scene
