#pragma once
// Shadow maps for directional lights. ShadowAtlas renders one map per shadowed light (orthographic, over a
// sphere that holds the scene) into an R32_UINT image of light-clip depth and caster id, 16 bits each
// (shaders/shadow.h), and copies it into its slot of one texel buffer, the atlas, which receivers fetch
// (a uniform texel buffer: on lavapipe a storage-buffer read at a per-fragment offset is a loop over the
// lanes): bilinear 2 x 2 percentage-closer filtering. A receiver ignores its own id, so that a captured object,
// whose textures already hold its own shadows, is darkened only by others; CG meshes, which receive
// every shadow, share one id. ShadowCasterPass holds the depth-only pipelines the casters draw with
// (PbrMeshPass::castShadow, BtfModelPass::castShadow).
#include <span>

#include <glm/glm.hpp>

#include "engine/vk/buffer.h"
#include "engine/vk/image.h"
#include "engine/vk/pipeline.h"
#include "engine/vk/shader.h"
#include "engine/vk/texel_buffer.h"
#include "shaders/layout.h"

namespace btfx::engine {

class Device;

class ShadowAtlas {
public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R32_UINT; // the map and the atlas's texels
  static constexpr uint32_t kMaxCasterId = 0xFFFFu;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
  // Both sides of every triangle cast (open meshes; no light leaks through thin parts).
  static GraphicsState graphicsState();
  // For closed meshes: back faces culled. The light's clip space mirrors the world (lightViewProjection
  // looks down -z with depth growing away from the light), so a face counter-clockwise seen from outside
  // is clockwise in the map.
  static GraphicsState closedGraphicsState();

  // `maps` maps of size x size texels (4 bytes each).
  ShadowAtlas(const Device& device, uint32_t size, uint32_t maps);

  // Orders this frame's copies after the fragment reads of frames before it; once per frame, first.
  void beginFrame(VkCommandBuffer cmd);
  // Clears the map image and begins rendering into it; casters draw between beginMap and endMap. Only
  // `area` of the map (texels) is cleared, drawn and copied: where receivers look it up
  // (receiverArea); the rest of the slot keeps what it held. The whole map by default.
  void beginMap(VkCommandBuffer cmd, const VkRect2D* area = nullptr);
  // Ends rendering and copies the map's area into `slot`.
  void endMap(VkCommandBuffer cmd, uint32_t slot, const VkRect2D* area = nullptr);
  // The texels a lookup at these points (light clip space x, y) can read, with a margin for the
  // normal offset and the 2 x 2 filter, clamped to the map.
  VkRect2D receiverArea(std::span<const glm::dvec2> lightClipPoints) const;
  // Makes the copies visible to the frame's fragment shaders; once per frame, after the last map.
  void endFrame(VkCommandBuffer cmd);

  VkBufferView view() const { return texels_.view(); }
  const Buffer& buffer() const { return texels_.buffer(); } // the atlas's texels, map after map (a transfer source)
  uint32_t size() const { return size_; }
  uint32_t maps() const { return maps_; }
  VkDeviceSize bytes() const { return texels_.buffer().size(); }

  // World to the light's clip space: looking along -towardLight, x and y over the sphere's extent, depth
  // 0..1 over its diameter.
  static glm::dmat4 lightViewProjection(const glm::dvec3& towardLight, const glm::dvec3& centre, double radius);
  // The lookup a receiver hands its shader: `receiverToLightClip` from the receiver's frame, its own
  // caster id (or BTFX_SELF_NONE), the light left in shadow (0..1) and the normal offset (world units).
  gpu::ShadowLookup lookup(const glm::mat4& receiverToLightClip, uint32_t slot, uint32_t self, float floor,
                           float normalOffset) const;
  // A lookup that finds no shadow: every point lies past the far plane (the filter still reads the
  // atlas's first BTFX_NO_SHADOW_SIZE^2 texels).
  static gpu::ShadowLookup none();
  // What a receiver binds where its frame has no shadow maps: the texels a lookup from none() reads.
  static TexelBuffer emptyAtlas(const Device& device);

private:
  uint32_t size_, maps_;
  Image color_, depth_;
  TexelBuffer texels_; // the atlas
};

class ShadowCasterPass {
public:
  explicit ShadowCasterPass(const Device& device);
  // A conventional mesh: MeshVertex storage buffer and an index buffer. `closed`: a closed mesh wound
  // counter-clockwise seen from outside (PbrMeshPass), drawn with its back faces culled. The nearest
  // surface along a ray into a closed mesh is a front face, so the map is the same; and the faces turned
  // away from the light, which the depth test would have rejected, are not rasterised (the table's
  // bottom under its top: about a quarter of the map's time).
  void drawMesh(VkCommandBuffer cmd, const VkDescriptorBufferInfo& vertices, VkBuffer indexBuffer, uint32_t firstIndex, uint32_t indexCount,
                const glm::mat4& objectToLightClip, uint32_t casterId, bool closed = false) const;
  // A captured object's mesh: x y z floats and a storage buffer of 3 indices per triangle. `closed`: a
  // closed mesh wound outward (an acquired one), drawn with its back faces culled as for drawMesh.
  void drawBtf(VkCommandBuffer cmd, const VkDescriptorBufferInfo& positions, const VkDescriptorBufferInfo& indices,
               uint32_t indexCount, const glm::mat4& objectToLightClip, uint32_t casterId, bool closed = false) const;

private:
  Shader meshVertex_, btfVertex_, fragment_;
  Pipeline mesh_, closedMesh_, btf_, closedBtf_;
};

} // namespace btfx::engine
