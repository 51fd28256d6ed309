#include "engine/vk/render_target.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <string>

#include "base/error.h"
#include "image/srgb.h"

#include "engine/vk/buffer.h"
#include "engine/vk/device.h"

namespace btfx::engine {

void beginOffscreenRendering(VkCommandBuffer cmd, VkImageView colorView, VkImageView depthView, VkExtent2D size,
                             const VkClearColorValue& clear, bool storeDepth, bool loadColor, const VkRect2D* area) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = colorView;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = loadColor ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = clear;
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depthView;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = storeDepth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  const VkRect2D scissor = area ? *area : VkRect2D{{0, 0}, size};
  info.renderArea = scissor;
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &color;
  info.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &info);
  const VkViewport viewport{0, 0, float(size.width), float(size.height), 0, 1};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

bool RenderTarget::supportsColorFormat(VkFormat format) {
  return format == kColorFormat || format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_R8G8B8A8_SRGB;
}

uint32_t RenderTarget::texelBytes(VkFormat format) { return format == kColorFormat ? 16 : 4; }

// Where an 8-bit format stores red and blue within a texel (green at 1, alpha at 3).
static size_t redByte(VkFormat format) { return format == VK_FORMAT_B8G8R8A8_SRGB ? 2 : 0; }
static size_t blueByte(VkFormat format) { return 2 - redByte(format); }

std::vector<std::byte> RenderTarget::encodePixels(const image::ImageData& pixels, VkFormat format) {
  std::vector<std::byte> out(pixels.rgba.size() / 4 * texelBytes(format));
  if (format == kColorFormat) {
    std::memcpy(out.data(), pixels.rgba.data(), out.size());
    return out;
  }
  const size_t red = redByte(format), blue = blueByte(format);
  for (size_t i = 0; i < pixels.rgba.size(); i += 4) {
    out[i + red] = std::byte(image::linearToSrgb8(pixels.rgba[i + 0]));
    out[i + 1] = std::byte(image::linearToSrgb8(pixels.rgba[i + 1]));
    out[i + blue] = std::byte(image::linearToSrgb8(pixels.rgba[i + 2]));
    out[i + 3] = std::byte(image::unorm8(pixels.rgba[i + 3]));
  }
  return out;
}

static VkFormat checkedColorFormat(VkFormat format) {
  if (!RenderTarget::supportsColorFormat(format))
    throw Failure(runtimeError("RenderTarget: colour format " + std::to_string(int(format)) +
                               " is not RGBA32F or an 8-bit sRGB format"));
  return format;
}

RenderTarget::RenderTarget(const Device& device, uint32_t width, uint32_t height, bool readableDepth, VkFormat color)
    : device_(&device),
      color_(device, width, height, checkedColorFormat(color),
             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT), // DST: a background copied in
      depth_(device, width, height, kDepthFormat,
             VkImageUsageFlags(VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT) | (readableDepth ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : 0u)),
      readableDepth_(readableDepth) {}

void RenderTarget::begin(VkCommandBuffer cmd, std::array<float, 4> clear) {
  transitionImage(cmd, color_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  transitionImage(cmd, depth_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  colorLayout_ = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;

  VkClearColorValue value;
  std::memcpy(value.float32, clear.data(), sizeof(float) * 4);
  beginOffscreenRendering(cmd, color_.view(), depth_.view(), {width(), height()}, value, readableDepth_);
}

void RenderTarget::begin(VkCommandBuffer cmd, const Buffer& background) {
  transitionImage(cmd, color_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {width(), height(), 1};
  vkCmdCopyBufferToImage(cmd, background.handle(), color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  transitionImage(cmd, color_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  transitionImage(cmd, depth_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  colorLayout_ = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  beginOffscreenRendering(cmd, color_.view(), depth_.view(), {width(), height()}, VkClearColorValue{}, readableDepth_, true);
}

void RenderTarget::end(VkCommandBuffer cmd) { vkCmdEndRendering(cmd); }

Readback RenderTarget::recordReadback(Frame& frame) {
  const VkDeviceSize bytes = VkDeviceSize(width()) * height() * texelBytes(colorFormat());
  Readback out{std::make_shared<Buffer>(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback), colorFormat(),
               nullptr, width(), height()};
  frame.keep(out.buffer);
  transitionImage(frame.cmd(), color_, colorLayout_, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {width(), height(), 1};
  vkCmdCopyImageToBuffer(frame.cmd(), color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, out.buffer->handle(), 1, &region);
  if (readableDepth_) {
    out.depth = std::make_shared<Buffer>(*device_, VkDeviceSize(width()) * height() * sizeof(float),
                                         VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    frame.keep(out.depth);
    // begin() leaves depth in the attachment layout; the next begin() starts again from UNDEFINED.
    transitionImage(frame.cmd(), depth_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    vkCmdCopyImageToBuffer(frame.cmd(), depth_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, out.depth->handle(), 1, &region);
  }
  recordMemoryBarrier(frame.cmd(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
  colorLayout_ = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  return out;
}

image::ImageData RenderTarget::readback() {
  FrameContext frames(*device_, 1);
  const Readback r = recordReadback(frames.begin());
  frames.submit();
  frames.wait();
  return r.image();
}

image::ImageData Readback::image() const {
  image::ImageData out{int(width), int(height)};
  if (format == RenderTarget::kColorFormat) {
    std::memcpy(out.rgba.data(), buffer->mapped(), out.rgba.size() * sizeof(float));
  } else { // 8-bit sRGB colour, linear alpha: back to linear floats, which encode to the same codes
    const std::array<float, 256>& linear = image::srgb8ToLinearTable();
    const size_t red = redByte(format), blue = blueByte(format);
    const auto* codes = static_cast<const uint8_t*>(buffer->mapped());
    for (size_t i = 0; i < out.rgba.size(); i += 4) {
      out.rgba[i + 0] = linear[codes[i + red]];
      out.rgba[i + 1] = linear[codes[i + 1]];
      out.rgba[i + 2] = linear[codes[i + blue]];
      out.rgba[i + 3] = float(codes[i + 3]) / 255.0f;
    }
  }
  if (depth) {
    out.depth.resize(size_t(width) * height);
    std::memcpy(out.depth.data(), depth->mapped(), out.depth.size() * sizeof(float));
  }
  return out;
}

} // namespace btfx::engine

namespace btfx::engine {

void RenderTarget::recordBlit(VkCommandBuffer cmd, VkImage dst, VkExtent2D dstSize, VkFormat dstFormat) {
  transitionImage(cmd, color_, colorLayout_, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  colorLayout_ = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  const bool same = dstSize.width == width() && dstSize.height == height();
  if (same && dstFormat == colorFormat()) { // a window's own format: a plain copy (llvmpipe: a memcpy)
    VkImageCopy copy{};
    copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.extent = {width(), height(), 1};
    vkCmdCopyImage(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    return;
  }
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {int32_t(width()), int32_t(height()), 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[1] = {int32_t(dstSize.width), int32_t(dstSize.height), 1};
  // Same size: one texel to one pixel, and llvmpipe's nearest sampling costs far less than its linear.
  vkCmdBlitImage(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &region, same ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
}

} // namespace btfx::engine
