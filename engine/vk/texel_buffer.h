#pragma once
// A buffer of texels with its buffer view: RGBA32F for the decode path's texture cache (the default);
// R32_UINT for the shadow maps (engine/render/shadow_map.h). Compute shaders write
// it as a storage texel buffer (imageBuffer), transfers copy into it, and the fragment pass reads it as a
// uniform texel buffer (samplerBuffer): on lavapipe a texel fetch is one vector gather, where a storage
// buffer read at a per-fragment offset is a loop over the lanes, one per component. The range is
// maxTexelBufferElements texels (lavapipe: 128 Mi, 2 GiB), beyond maxStorageBufferRange's 128 MiB.
#include <cstdint>

#include <vulkan/vulkan.h>

#include "engine/vk/buffer.h"

namespace btfx::engine {

class Device;

class TexelBuffer {
public:
  TexelBuffer() = default;
  // Throws Failure(Runtime) past the device's maxTexelBufferElements, naming `what`.
  TexelBuffer(const Device& device, uint64_t texels, MemoryUse use, const char* what, VkFormat format = kFormat);
  ~TexelBuffer();
  TexelBuffer(TexelBuffer&& o) noexcept { *this = std::move(o); }
  TexelBuffer& operator=(TexelBuffer&& o) noexcept;
  TexelBuffer(const TexelBuffer&) = delete;
  TexelBuffer& operator=(const TexelBuffer&) = delete;

  static constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  static constexpr uint32_t kFloatsPerTexel = 4;
  // Bytes of one texel of the formats a TexelBuffer takes: kFormat and VK_FORMAT_R32_UINT.
  static uint32_t texelBytes(VkFormat format);

  const Buffer& buffer() const { return buffer_; }
  VkBufferView view() const { return view_; }
  uint64_t texels() const { return texels_; }

private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  Buffer buffer_;
  VkBufferView view_ = VK_NULL_HANDLE;
  uint64_t texels_ = 0;
};

} // namespace btfx::engine
