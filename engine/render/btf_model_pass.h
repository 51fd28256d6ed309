#pragma once
// Renders a compressed model (paper section 5). Each frame's conditions are sampled on the CPU
// (frame_plan.h): nine (view, light) samples per triangle corner. Two paths give the same picture:
// - decode: the textures the frame newly references are decoded by a compute pass into a texture cache
//   (reused across frames), and a raster pass blends nine samples per corner and the three corners
//   across each triangle. Its per-fragment cost does not depend on the term count.
// - factored: decoding is linear, so a compute pass blends each term's condition factor per corner
//   (3 (K + 1) floats per channel tensor), and each fragment sums K terms against the texel mode. No
//   cache; its cost grows with K.
// prepare() records the compute work outside any rendering; draw() records inside a RenderTarget
// frame, so the model shares depth with whatever else the frame draws.
#include <memory>
#include <optional>

#include "format/model_format.h"
#include "engine/vk/buffer.h"
#include "engine/render/camera.h"
#include "engine/render/frame_plan.h"
#include "engine/render/gpu_model.h"
#include "image/image_data.h"
#include "engine/vk/pipeline.h"
#include "engine/vk/shader.h"
#include "engine/vk/texel_buffer.h"
#include "engine/render/texture_source.h"

namespace btfx::engine {

class Device;

enum class RenderPath { Decode, Factored };
const char* renderPathName(RenderPath path);

// What one frame asked of the compute pass.
struct FrameStats {
  size_t texturesUsed = 0;    // distinct (polygon, view, light) textures the frame references
  size_t texturesDecoded = 0; // decode path: new textures decoded this frame (the rest were cached)
};

class BtfModelPass {
public:
  // cacheSlots bounds the decoded textures kept (each channels x texels floats); unused by the factored
  // path, which needs a source with factors (a compressed model). `source` must outlive the pass.
  BtfModelPass(const Device& device, TextureSource& source, RenderPath path, uint32_t cacheSlots);

  // Samples the frame's conditions and records the compute work plus the barrier before the fragment
  // reads. The per-frame buffers are rewritten: wait for the previous frame before calling again. On the
  // decode path, a frame whose conditions equal the last one's (a still camera and light, no deformation,
  // the same visible triangles) reuses its plan and its cached textures: nothing is sampled or decoded.
  FrameStats prepare(VkCommandBuffer cmd, const FrameConditions& conditions);
  // alpha: apply the paper's alpha blend where the source has alpha (decode path; the factored path
  // draws opaque).
  void draw(VkCommandBuffer cmd, const glm::mat4& objectToClip, bool alpha = true) const;
  // Draws a deformed copy of the mesh (same topology, x y z per vertex) instead of the model's own.
  void setPositions(std::span<const float> positions);

  RenderPath path() const { return path_; }
  // GPU memory the path keeps for decoded data: the texture cache, or the coefficient buffer.
  VkDeviceSize workingBytes() const { return path_ == RenderPath::Decode ? cache_.buffer().size() : coefficients_.size(); }

private:
  FrameStats prepareDecode(VkCommandBuffer cmd, const FrameConditions& conditions);
  FrameStats prepareFactored(VkCommandBuffer cmd, const FrameConditions& conditions);
  // A host-visible per-frame buffer that grows when needed and is otherwise reused.
  void upload(Buffer& buffer, const void* data, size_t bytes);
  // The conditions with the source's presence flags, when it has missing textures.
  FrameConditions withPresence(const FrameConditions& conditions);
  // Whether the decode path's last plan holds for these conditions.
  bool samePlan(const FrameConditions& conditions) const;

  const Device* device_;
  TextureSource* source_;
  RenderPath path_;
  const GpuModel* gpuModel_; // null for sources without factors
  std::vector<uint32_t> indices_;
  uint32_t side_;
  Shader vertex_, fragment_, factorShader_;
  Pipeline pipeline_, factorPipeline_;
  Buffer positions_, indexBuffer_, coefficients_, samples_;
  TexelBuffer cache_;
  TextureCache textureCache_;
  struct PlanKey {
    glm::dvec3 toCamera, toLight;
    DirectionLattice views, lights;
    std::vector<uint8_t> visible;
    size_t texturesUsed = 0;
  };
  std::optional<PlanKey> lastPlan_; // the decode path's last plan, when it can be reused
};

// The model on its turntable at `turntableDegrees`, seen by `camera`, lit from `lightDirection` (world
// frame, toward the light). One frame, headless, read back linear.
struct BtfView {
  Camera camera;
  double turntableDegrees = 0;
  glm::dvec3 lightDirection{0, 1, 0};
  // Overrides of where the lattice elevations start; unset: the model's (or database's) own.
  std::optional<double> viewElevationStart, lightElevationStart;
  // The paper's alpha blend (5.2) where the model has alpha; the decode path only.
  bool alpha = true;
  std::array<float, 4> background{0, 0, 0, 1};
  // A deformed mesh (x y z per vertex, the model's topology); empty: undeformed. Conditions are looked
  // up with the per-vertex rotations fitted from it (deformation.h).
  std::vector<float> deformedPositions;
  RenderPath path = RenderPath::Decode;
};
image::ImageData renderBtfModel(const Device& device, const format::Model& model, const BtfView& view);
// The same for any texture source (a raw database: DatabaseTextureSource).
image::ImageData renderView(const Device& device, TextureSource& source, const BtfView& view);

// One view's per-frame inputs: the conditions (pointing into `rotations`, hence not copyable) and the
// object-to-clip transform.
struct ViewFrame {
  ViewFrame(const TextureSource& source, const BtfView& view);
  ViewFrame(const ViewFrame&) = delete;
  ViewFrame& operator=(const ViewFrame&) = delete;
  FrameConditions conditions;
  std::vector<glm::dmat3> rotations;
  std::vector<uint8_t> visible;
  glm::mat4 objectToClip{1.0f};
};

// Texture-cache slots that hold every texture one frame of the model can reference.
uint32_t cacheSlotsFor(const TextureSource& source, bool deformed);

} // namespace btfx::engine
