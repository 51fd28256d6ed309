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
// frame, so the model shares depth with whatever else the frame draws. Both record into a Frame of a
// FrameContext (engine/vk/frame_context.h): per-frame data goes to the frame's upload ring or to buffers
// the frame keeps, so several frames may be in flight.
#include <memory>
#include <optional>

#include "format/model_format.h"
#include "engine/vk/buffer.h"
#include "engine/vk/frame_context.h"
#include "engine/render/camera.h"
#include "engine/render/decode_prefetch.h"
#include "engine/render/frame_plan.h"
#include "engine/render/gpu_model.h"
#include "engine/vk/pipeline.h"
#include "engine/vk/render_target.h"
#include "engine/vk/shader.h"
#include "engine/vk/texel_buffer.h"
#include "engine/render/texture_source.h"

namespace btfx::engine {

class Device;
class ShadowCasterPass;

enum class RenderPath { Decode, Factored };
const char* renderPathName(RenderPath path);

// What one frame asked of the compute pass.
struct FrameStats {
  size_t texturesUsed = 0;    // distinct (polygon, view, light) textures the frame references
  size_t texturesDecoded = 0; // decode path: new textures decoded this frame (the rest were cached)
  size_t texturesAhead = 0;   // of those, decoded ahead for coming frames (decode_prefetch.h)
};

class BtfModelPass {
public:
  // cacheSlots bounds the decoded textures kept (each channels x texels floats); unused by the factored
  // path, which needs a source with factors (a compressed model). `source` must outlive the pass.
  // `colorFormat`: that of the RenderTarget it draws into.
  BtfModelPass(const Device& device, TextureSource& source, RenderPath path, uint32_t cacheSlots,
               VkFormat colorFormat = RenderTarget::kColorFormat);

  // Samples the frame's conditions and records the compute work, after a barrier that orders it behind
  // the reads of frames still in flight and before this frame's vertex and fragment reads. On the
  // decode path, a frame whose conditions equal the last one's (a still camera and light, no deformation,
  // the same visible triangles) reuses its plan and its cached textures: nothing is sampled, uploaded or
  // decoded.
  FrameStats prepare(Frame& frame, const FrameConditions& conditions);
  // How one draw lands in the frame. alpha: the paper's alpha blend where the source has alpha (decode
  // path; the factored path draws opaque). tint: the light's colour x intensity (1: the rig's lamp).
  // additive: adds to a surface this pass already drew in the frame (a further light: the BTF is linear
  // in the light, so an object under several lights is the sum of its per-light lookups).
  // shadow: the draw's light's shadow map lookup from the object frame (ShadowAtlas::lookup, with this
  // object's caster id as `self`) and the atlas; unset: no shadow.
  struct DrawOptions {
    bool alpha = true;
    glm::vec3 tint{1.0f};
    bool additive = false;
    std::optional<gpu::ShadowLookup> shadow;
    VkBufferView shadowAtlas = VK_NULL_HANDLE;
  };
  void draw(Frame& frame, const glm::mat4& objectToClip, bool alpha = true) const {
    draw(frame, objectToClip, DrawOptions{alpha, glm::vec3(1.0f), false});
  }
  void draw(Frame& frame, const glm::mat4& objectToClip, const DrawOptions& options) const;
  // Draws a deformed copy of the mesh (same topology, x y z per vertex) instead of the model's own, from
  // the next frame drawn on; frames in flight keep the positions they were recorded with.
  void setPositions(std::span<const float> positions);
  // Records the mesh (deformed, if set) into a shadow map (between ShadowAtlas::beginMap and endMap);
  // `closed`: it is closed and wound outward, so its back faces are culled (ShadowCasterPass::drawBtf).
  void castShadow(Frame& frame, const ShadowCasterPass& casters, const glm::mat4& objectToLightClip, uint32_t casterId,
                  bool closed = false) const;

  // Decoding ahead of the camera (decode path; on by default).
  void setPrefetch(const PrefetchOptions& options) { prefetch_.setOptions(options); }

  RenderPath path() const { return path_; }
  // The decode path's texture cache: textures it holds now, and its slots (both 0 on the factored path).
  size_t cachedTextures() const { return path_ == RenderPath::Decode ? textureCache_.resident() : 0; }
  uint32_t cacheSlots() const { return path_ == RenderPath::Decode ? textureCache_.slots() : 0; }
  // GPU memory the path keeps for decoded data: the texture cache, or the coefficient buffer.
  VkDeviceSize workingBytes() const { return (path_ == RenderPath::Decode ? cache_ : coefficients_).buffer().size(); }
  // Device-local memory the path holds: the source's factors on the GPU (shared by every pass of the
  // source; none for a raw database) and the working set.
  VkDeviceSize gpuBytes() const { return (gpuModel_ ? gpuModel_->bytes() : 0) + workingBytes(); }

private:
  FrameStats prepareDecode(Frame& frame, const FrameConditions& conditions);
  FrameStats prepareFactored(Frame& frame, const FrameConditions& conditions);
  // Per-triangle data for the draw: a host-visible buffer of the pool that no frame in flight holds
  // (reused, grown when needed), filled with `bytes`.
  void upload(const void* data, size_t bytes);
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
  VkFormat colorFormat_;
  Shader vertex_, fragment_, factorShader_;
  Pipeline pipeline_, factorPipeline_;
  mutable std::optional<Pipeline> additivePipeline_; // made on the first additive draw
  std::shared_ptr<Buffer> positions_;
  Buffer indexBuffer_;
  TexelBuffer coefficients_; // factored path: K + 1 RGBA texels per channel tensor, the corners in xyz
  TexelBuffer noAtlas_; // bound where the draw has no shadow map
  // The per-triangle data of the last plan (samples or conditions), and the pool it comes from: a buffer
  // is free when only the pool holds it (frames keep what they draw with until they retire).
  std::shared_ptr<Buffer> samples_;
  std::vector<std::shared_ptr<Buffer>> samplesPool_;
  TexelBuffer cache_;
  TextureCache textureCache_;
  DecodePrefetch prefetch_;
  struct PlanKey {
    glm::dvec3 toCamera, toLight;
    DirectionLattice views, lights;
    std::vector<uint8_t> visible;
    size_t texturesUsed = 0;
  };
  std::optional<PlanKey> lastPlan_; // the decode path's last plan, when it can be reused
};

} // namespace btfx::engine
