#pragma once
// An offscreen frame: a linear RGBA32F colour image and a D32 depth image, drawn into with dynamic
// rendering. Any pass (btfx models, conventional CG meshes) records between begin() and end() and
// shares the depth buffer. readback() copies the colour image to the CPU.
#include <array>

#include "engine/vk/image.h"
#include "image/image_data.h"
#include "engine/vk/pipeline.h"

namespace btfx::engine {

class Device;

class RenderTarget {
public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  RenderTarget(const Device& device, uint32_t width, uint32_t height);
  // The attachment formats every pass that draws into a RenderTarget builds its pipeline with.
  static GraphicsState graphicsState() {
    GraphicsState s;
    s.colorFormats = {kColorFormat};
    s.depthFormat = kDepthFormat;
    return s;
  }

  // Clears colour to `clear` (linear RGBA) and depth to 1, sets viewport and scissor to the whole frame.
  void begin(VkCommandBuffer cmd, std::array<float, 4> clear);
  void end(VkCommandBuffer cmd);
  // Waits for the device, copies the colour image out. Call outside begin()/end().
  image::ImageData readback();
  // Records a blit of the finished frame onto `dst` (in TRANSFER_DST_OPTIMAL layout), scaled to its size:
  // how a window presents a frame. Call after end().
  void recordBlit(VkCommandBuffer cmd, VkImage dst, VkExtent2D dstSize);

  uint32_t width() const { return color_.width(); }
  uint32_t height() const { return color_.height(); }

private:
  const Device* device_;
  Image color_;
  Image depth_;
  VkImageLayout colorLayout_ = VK_IMAGE_LAYOUT_UNDEFINED;
};

} // namespace btfx::engine
