#include "engine/vk/texture.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "base/error.h"
#include "engine/vk/buffer.h"
#include "engine/vk/device.h"
#include "engine/vk/vk_check.h"
#include "image/srgb.h"

namespace btfx::engine {
namespace {

uint32_t levelCount(int width, int height) {
  uint32_t levels = 1;
  for (int side = std::max(width, height); side > 1; side /= 2) ++levels;
  return levels;
}

// RGBA8 sRGB codes of straight colour (the image's is premultiplied), alpha linear.
void encode(const image::ImageData& level, uint8_t* out) {
  for (size_t i = 0; i < level.rgba.size(); i += 4) {
    const float a = level.rgba[i + 3], unassociate = a > 0.0f && a < 1.0f ? 1.0f / a : 1.0f;
    for (size_t c = 0; c < 3; ++c) out[i + c] = image::linearToSrgb8(level.rgba[i + c] * unassociate);
    out[i + 3] = image::unorm8(a);
  }
}

} // namespace

Texture::Texture(const Device& device, const image::ImageData& pixels) : device_(device.handle()) {
  if (pixels.width <= 0 || pixels.height <= 0 || pixels.rgba.size() != size_t(pixels.width) * size_t(pixels.height) * 4)
    throw Failure(runtimeError("Texture: an empty or malformed image"));
  const uint32_t levels = levelCount(pixels.width, pixels.height);
  image_ = Image(device, uint32_t(pixels.width), uint32_t(pixels.height), kFormat,
                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, levels);

  // Every level into one staging buffer, each made from the one above it.
  std::vector<image::ImageData> chain{pixels};
  for (uint32_t l = 1; l < levels; ++l)
    chain.push_back(image::resizeImage(chain.back(), std::max(1, chain.back().width / 2), std::max(1, chain.back().height / 2)));
  VkDeviceSize bytes = 0;
  for (const image::ImageData& level : chain) bytes += VkDeviceSize(level.rgba.size());
  Buffer staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize offset = 0;
  for (uint32_t l = 0; l < levels; ++l) {
    encode(chain[l], static_cast<uint8_t*>(staging.mapped()) + offset);
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
    region.imageExtent = {uint32_t(chain[l].width), uint32_t(chain[l].height), 1};
    regions.push_back(region);
    offset += VkDeviceSize(chain[l].rgba.size());
  }
  device.submitAndWait([&](VkCommandBuffer cmd) {
    transitionImage(cmd, image_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    vkCmdCopyBufferToImage(cmd, staging.handle(), image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(regions.size()),
                           regions.data());
    transitionImage(cmd, image_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  });

  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = VK_FILTER_LINEAR;
  info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.maxLod = float(levels);
  VK_CHECK(vkCreateSampler(device_, &info, nullptr, &sampler_));
}

Texture& Texture::operator=(Texture&& o) noexcept {
  if (this != &o) {
    if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
    device_ = std::exchange(o.device_, VK_NULL_HANDLE);
    image_ = std::move(o.image_);
    sampler_ = std::exchange(o.sampler_, VK_NULL_HANDLE);
  }
  return *this;
}

Texture::~Texture() {
  if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
}

} // namespace btfx::engine
