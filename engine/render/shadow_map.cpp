#include "engine/render/shadow_map.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/vk/device.h"
#include "engine/vk/render_target.h"

namespace btfx::engine {

GraphicsState ShadowAtlas::graphicsState() {
  GraphicsState s;
  s.colorFormats = {kColorFormat};
  s.depthFormat = kDepthFormat;
  s.cullMode = VK_CULL_MODE_NONE; // both sides cast: open meshes, and no light leaks through thin parts
  return s;
}

GraphicsState ShadowAtlas::closedGraphicsState() {
  GraphicsState s = graphicsState();
  s.cullMode = VK_CULL_MODE_BACK_BIT;
  s.frontFace = VK_FRONT_FACE_CLOCKWISE;
  return s;
}

ShadowAtlas::ShadowAtlas(const Device& device, uint32_t size, uint32_t maps)
    : size_(size), maps_(std::max(maps, 1u)),
      color_(device, size, size, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
      depth_(device, size, size, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT),
      texels_(device, uint64_t(size) * size * maps_, MemoryUse::DeviceLocal, "the shadow maps", kColorFormat) {}

void ShadowAtlas::beginFrame(VkCommandBuffer cmd) {
  recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

void ShadowAtlas::beginMap(VkCommandBuffer cmd, const VkRect2D* area) {
  transitionImage(cmd, color_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  transitionImage(cmd, depth_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  VkClearColorValue empty;
  empty.uint32[0] = BTFX_SHADOW_EMPTY_TEXEL;
  beginOffscreenRendering(cmd, color_.view(), depth_.view(), {size_, size_}, empty, false, false, area);
}

void ShadowAtlas::endMap(VkCommandBuffer cmd, uint32_t slot, const VkRect2D* area) {
  vkCmdEndRendering(cmd);
  transitionImage(cmd, color_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  const VkRect2D a = area ? *area : VkRect2D{{0, 0}, {size_, size_}};
  VkBufferImageCopy region{};
  region.bufferOffset = (VkDeviceSize(slot) * size_ * size_ + VkDeviceSize(a.offset.y) * size_ + VkDeviceSize(a.offset.x)) *
                        TexelBuffer::texelBytes(kColorFormat); // the atlas keeps the map's rows: texel (x, y) at y * size + x
  region.bufferRowLength = size_;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {a.offset.x, a.offset.y, 0};
  region.imageExtent = {a.extent.width, a.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, texels_.buffer().handle(), 1, &region);
}

VkRect2D ShadowAtlas::receiverArea(std::span<const glm::dvec2> points) const {
  // shadow.h's shadowCoord: texel centres at integers. Margin: the normal offset (1.5 texels), the
  // filter's second texel and rounding.
  constexpr double kMargin = 4.0;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const glm::dvec2& p : points) {
    const glm::dvec2 texel = (p * 0.5 + 0.5) * double(size_) - 0.5;
    lo = glm::min(lo, texel), hi = glm::max(hi, texel);
  }
  if (points.empty()) return {{0, 0}, {size_, size_}};
  const auto clampTexel = [this](double v) { return int32_t(std::clamp(v, 0.0, double(size_))); };
  const int32_t x0 = clampTexel(std::floor(lo.x - kMargin)), y0 = clampTexel(std::floor(lo.y - kMargin));
  const int32_t x1 = clampTexel(std::ceil(hi.x + kMargin) + 1.0), y1 = clampTexel(std::ceil(hi.y + kMargin) + 1.0);
  if (x1 <= x0 || y1 <= y0) return {{0, 0}, {1, 1}}; // nothing to receive: one texel, still a valid area
  return {{x0, y0}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

void ShadowAtlas::endFrame(VkCommandBuffer cmd) {
  recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

glm::dmat4 ShadowAtlas::lightViewProjection(const glm::dvec3& towardLight, const glm::dvec3& centre, double radius) {
  const glm::dvec3 d = glm::normalize(towardLight);
  const glm::dvec3 up = std::abs(d.y) > 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dmat4 view = glm::lookAt(centre + 2.0 * radius * d, centre, up); // right-handed, looking down -z
  // Orthographic, Vulkan clip space: x, y over [-radius, radius], depth 0..1 from radius to 3 radius.
  glm::dmat4 p(1.0);
  p[0][0] = 1.0 / radius;
  p[1][1] = 1.0 / radius;
  p[2][2] = -1.0 / (2.0 * radius);
  p[3][2] = -0.5; // z_view = -radius -> 0, z_view = -3 radius -> 1
  return p * view;
}

gpu::ShadowLookup ShadowAtlas::lookup(const glm::mat4& receiverToLightClip, uint32_t slot, uint32_t self, float floor,
                                      float normalOffset) const {
  gpu::ShadowLookup s{};
  s.toShadow = receiverToLightClip;
  s.slot = slot;
  s.size = size_;
  s.self = self;
  s.params = glm::vec4(2.0f / float(size_), floor, normalOffset, 0.0f); // bias: two texels of depth at 45 degrees
  return s;
}

gpu::ShadowLookup ShadowAtlas::none() {
  gpu::ShadowLookup s{};
  s.toShadow = glm::mat4(0.0f); // every point to depth 2, past the far plane: lit
  s.toShadow[3] = glm::vec4(0.0f, 0.0f, 2.0f, 1.0f);
  s.slot = 0;
  s.size = BTFX_NO_SHADOW_SIZE;
  s.self = BTFX_SELF_NONE;
  s.params = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  return s;
}

TexelBuffer ShadowAtlas::emptyAtlas(const Device& device) {
  return TexelBuffer(device, BTFX_NO_SHADOW_SIZE * BTFX_NO_SHADOW_SIZE, MemoryUse::DeviceLocal, "an empty shadow atlas", kColorFormat);
}

ShadowCasterPass::ShadowCasterPass(const Device& device)
    : meshVertex_(device, "shadow_mesh.vert"), btfVertex_(device, "shadow_btf.vert"), fragment_(device, "shadow.frag"),
      mesh_(Pipeline::graphics(device, meshVertex_, fragment_, ShadowAtlas::graphicsState(), sizeof(gpu::ShadowConstants))),
      closedMesh_(Pipeline::graphics(device, meshVertex_, fragment_, ShadowAtlas::closedGraphicsState(), sizeof(gpu::ShadowConstants))),
      btf_(Pipeline::graphics(device, btfVertex_, fragment_, ShadowAtlas::graphicsState(), sizeof(gpu::ShadowConstants))),
      closedBtf_(Pipeline::graphics(device, btfVertex_, fragment_, ShadowAtlas::closedGraphicsState(), sizeof(gpu::ShadowConstants))) {}

void ShadowCasterPass::drawMesh(VkCommandBuffer cmd, const VkDescriptorBufferInfo& vertices, VkBuffer indexBuffer, uint32_t firstIndex,
                                uint32_t indexCount,
                                const glm::mat4& objectToLightClip, uint32_t casterId, bool closed) const {
  const gpu::ShadowConstants c{objectToLightClip, casterId, 0, 0, 0};
  const Pipeline& pipeline = closed ? closedMesh_ : mesh_;
  pipeline.bind(cmd);
  pipeline.pushBuffers(cmd, {vertices});
  pipeline.pushConstants(cmd, c);
  vkCmdBindIndexBuffer(cmd, indexBuffer, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, indexCount, 1, firstIndex, 0, 0);
}

void ShadowCasterPass::drawBtf(VkCommandBuffer cmd, const VkDescriptorBufferInfo& positions, const VkDescriptorBufferInfo& indices,
                               uint32_t indexCount, const glm::mat4& objectToLightClip, uint32_t casterId, bool closed) const {
  const gpu::ShadowConstants c{objectToLightClip, casterId, 0, 0, 0};
  const Pipeline& pipeline = closed ? closedBtf_ : btf_;
  pipeline.bind(cmd);
  pipeline.pushBuffers(cmd, {positions, indices});
  pipeline.pushConstants(cmd, c);
  vkCmdDraw(cmd, indexCount, 1, 0, 0);
}

} // namespace btfx::engine
