#pragma once
// A 2D VkImage with its memory and one view of all its mip levels. Move-only; destroyed in the destructor.
#include <utility>

#include <vulkan/vulkan.h>

namespace btfx::engine {

class Device;

class Image {
public:
  Image() = default;
  Image(const Device& device, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage, uint32_t levels = 1);
  ~Image();
  Image(Image&& o) noexcept { *this = std::move(o); }
  Image& operator=(Image&& o) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  VkFormat format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  uint32_t levels() const { return levels_; }
  VkImageAspectFlags aspect() const;

private:
  void create(const Device& device, VkImageUsageFlags usage);
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  uint32_t width_ = 0, height_ = 0, levels_ = 1;
};

// Records a layout transition of the whole image (every mip level) with synchronization2 (all-commands scope on both
// sides: simple and correct; btfx's passes are few per frame).
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to);
inline void transitionImage(VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to) {
  transitionImage(cmd, image.handle(), image.aspect(), from, to);
}

} // namespace btfx::engine
