#pragma once
// Renders a compressed model (paper section 5): each frame is planned on the CPU (frame_plan.h), the
// textures it newly references are decoded by the compute pass into a texture cache, and a raster pass
// blends the nine samples per corner and the three corners across each triangle.
// prepare() records the decode outside any rendering; draw() records inside a RenderTarget frame, so
// the model shares depth with whatever else the frame draws.
#include <memory>

#include "compress/model_format.h"
#include "engine/buffer.h"
#include "engine/camera.h"
#include "engine/frame_plan.h"
#include "engine/gpu_model.h"
#include "engine/image_data.h"
#include "engine/model_decode_pass.h"
#include "engine/pipeline.h"
#include "engine/shader.h"

namespace btfx::engine {

class Device;

class BtfModelPass {
public:
  // cacheSlots bounds the decoded textures kept (each channels x texels floats).
  BtfModelPass(const Device& device, const compress::Model& model, uint32_t cacheSlots);

  // Plans the frame and records the decode of new textures plus the barrier before the fragment reads.
  // The per-frame buffers are rewritten: wait for the previous frame before calling again.
  const FramePlan& prepare(VkCommandBuffer cmd, const FrameConditions& conditions);
  void draw(VkCommandBuffer cmd, const glm::mat4& objectToClip) const;
  // Draws a deformed copy of the mesh (same topology, x y z per vertex) instead of the model's own.
  void setPositions(std::span<const float> positions);

  const GpuModel& model() const { return gpuModel_; }
  VkDeviceSize cacheBytes() const { return cache_.size(); }

private:
  const Device* device_;
  GpuModel gpuModel_;
  std::vector<uint32_t> indices_;
  uint32_t side_;
  ModelDecodePass decode_;
  Shader vertex_, fragment_;
  Pipeline pipeline_;
  Buffer positions_, indexBuffer_, cache_, requests_, samples_;
  TextureCache textureCache_;
  FramePlan plan_;
};

// The model on its turntable at `turntableDegrees`, seen by `camera`, lit from `lightDirection` (world
// frame, toward the light), with the model's lattice elevations starting at the given angles (the model
// file does not record them yet). One frame, headless, read back linear.
struct BtfView {
  Camera camera;
  double turntableDegrees = 0;
  glm::dvec3 lightDirection{0, 1, 0};
  double viewElevationStart = 0, lightElevationStart = -60;
  std::array<float, 4> background{0, 0, 0, 1};
  // A deformed mesh (x y z per vertex, the model's topology); empty: undeformed. Conditions are looked
  // up with the per-vertex rotations fitted from it (deformation.h).
  std::vector<float> deformedPositions;
};
ImageData renderBtfModel(const Device& device, const compress::Model& model, const BtfView& view);

} // namespace btfx::engine
