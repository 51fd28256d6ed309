#pragma once
// An offscreen frame: a colour image and a D32 depth image, drawn into with dynamic rendering. The
// colour is linear RGBA32F (what files and measurements are made from) or, for a window, its 8-bit sRGB
// format (a quarter of the bytes to clear and blend, and copied to the screen without conversion). Any pass (btfx models, conventional CG meshes) records between begin() and end() and
// shares the depth buffer. recordReadback() copies the colour image (and, where asked, the depth) to host memory in a frame;
// readback() does so in a frame of its own and waits.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "engine/vk/buffer.h"
#include "engine/vk/frame_context.h"
#include "engine/vk/image.h"
#include "image/image_data.h"
#include "engine/vk/pipeline.h"

namespace btfx::engine {

class Device;

// A colour image copied to host memory by a frame: image() is valid once that frame has retired.
struct Readback {
  std::shared_ptr<Buffer> buffer;
  VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT; // the target's: image() decodes 8-bit sRGB to linear floats
  std::shared_ptr<Buffer> depth; // the depth buffer's values (0..1) where the target's depth is readable; else null
  uint32_t width = 0, height = 0;
  image::ImageData image() const; // with ImageData::depth holding the buffer's values where depth was read
};

// Begins dynamic rendering into a colour and a depth attachment (both already in attachment layouts),
// clearing colour to `clear` (its float or its uint members, as the colour format reads them) and depth to 1, and sets viewport and scissor to the whole `size`: what
// every offscreen pass shares (RenderTarget, the shadow maps).
// `storeDepth` keeps the depth attachment's contents for a later copy (RenderTarget with readable depth).
// `loadColor` keeps the colour attachment's contents instead of clearing them (a background copied in).
// `area`: the part of the attachments rendered, cleared and stored (render area and scissor; the
// viewport stays the whole `size`); null: all of them.
void beginOffscreenRendering(VkCommandBuffer cmd, VkImageView color, VkImageView depth, VkExtent2D size, const VkClearColorValue& clear,
                             bool storeDepth = false, bool loadColor = false, const VkRect2D* area = nullptr);

class RenderTarget {
public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT; // the default
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
  // kColorFormat, or an 8-bit sRGB format a window presents (B8G8R8A8_SRGB, R8G8B8A8_SRGB).
  static bool supportsColorFormat(VkFormat format);
  // Bytes of one colour texel: 16 for kColorFormat, 4 for the 8-bit formats.
  static uint32_t texelBytes(VkFormat format);
  // `pixels` (linear RGBA, premultiplied) as texels of colour format `format`: what begin(cmd,
  // background) copies in. Readback::image() is its inverse, up to the 8-bit formats' rounding.
  static std::vector<std::byte> encodePixels(const image::ImageData& pixels, VkFormat format);

  // readableDepth: recordReadback() copies the depth buffer too (for EXR's Z channel). `color`: one of
  // supportsColorFormat()'s, else Failure(Runtime).
  RenderTarget(const Device& device, uint32_t width, uint32_t height, bool readableDepth = false, VkFormat color = kColorFormat);
  // The attachment formats every pass that draws into a target of colour format `color` builds its
  // pipeline with.
  static GraphicsState graphicsState(VkFormat color = kColorFormat) {
    GraphicsState s;
    s.colorFormats = {color};
    s.depthFormat = kDepthFormat;
    return s;
  }
  VkFormat colorFormat() const { return color_.format(); }

  // Clears colour to `clear` (linear RGBA) and depth to 1, sets viewport and scissor to the whole frame.
  void begin(VkCommandBuffer cmd, std::array<float, 4> clear);
  // The same, but the colour starts as `background`: width x height pixels of the colour format
  // (RGBA32F linear premultiplied, or 8-bit sRGB codes), row after row, copied in.
  void begin(VkCommandBuffer cmd, const Buffer& background);
  void end(VkCommandBuffer cmd);
  // Records the copy of the colour image into host memory the frame keeps. Call after end().
  Readback recordReadback(Frame& frame);
  // The same in a frame of its own, waited for: the colour image on the CPU. Call outside begin()/end().
  image::ImageData readback();
  // Records a blit of the finished frame onto `dst` (in TRANSFER_DST_OPTIMAL layout, of format
  // `dstFormat`), scaled to its size: how a window presents a frame. Call after end(). Of the same size
  // and format it is a copy.
  void recordBlit(VkCommandBuffer cmd, VkImage dst, VkExtent2D dstSize, VkFormat dstFormat);

  uint32_t width() const { return color_.width(); }
  uint32_t height() const { return color_.height(); }

private:
  const Device* device_;
  Image color_;
  Image depth_;
  bool readableDepth_;
  VkImageLayout colorLayout_ = VK_IMAGE_LAYOUT_UNDEFINED;
};

} // namespace btfx::engine
