#pragma once
// A sampled colour texture: an 8-bit sRGB image with its whole mip chain (made on the CPU from linear
// pixels, OpenCV's area filter level by level) and a trilinear sampler that repeats, ready in
// SHADER_READ_ONLY_OPTIMAL for fragment shaders (a combined image sampler: BindingResource's image).
// Move-only; destroyed in the destructor.
#include <utility>

#include <vulkan/vulkan.h>

#include "engine/vk/image.h"
#include "image/image_data.h"

namespace btfx::engine {

class Device;

class Texture {
public:
  static constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_SRGB;
  Texture() = default;
  // Uploads `pixels` (linear; premultiplied colour is divided back by alpha) and waits for the copy.
  // Throws Failure(Runtime) for an empty image or one the device cannot hold.
  Texture(const Device& device, const image::ImageData& pixels);
  ~Texture();
  Texture(Texture&& o) noexcept { *this = std::move(o); }
  Texture& operator=(Texture&& o) noexcept;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  VkDescriptorImageInfo descriptor() const { return {sampler_, image_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}; }
  uint32_t width() const { return image_.width(); }
  uint32_t height() const { return image_.height(); }
  uint32_t levels() const { return image_.levels(); }

private:
  VkDevice device_ = VK_NULL_HANDLE;
  Image image_;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

} // namespace btfx::engine
