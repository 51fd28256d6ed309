#include "engine/vk/texel_buffer.h"

#include <string>
#include <utility>

#include "base/error.h"
#include "engine/vk/device.h"
#include "engine/vk/vk_check.h"

namespace btfx::engine {

uint32_t TexelBuffer::texelBytes(VkFormat format) {
  switch (format) {
  case kFormat: return kFloatsPerTexel * sizeof(float);
  case VK_FORMAT_R32_UINT: return sizeof(uint32_t);
  default: throw Failure(runtimeError("TexelBuffer: format " + std::to_string(int(format)) + " is not one it takes"));
  }
}

TexelBuffer::TexelBuffer(const Device& device, uint64_t texels, MemoryUse use, const char* what, VkFormat format)
    : device_(device.handle()), texels_(texels ? texels : 1) {
  const uint64_t limit = device.properties().limits.maxTexelBufferElements;
  if (texels_ > limit)
    throw Failure(runtimeError(std::string(what) + " needs " + std::to_string(texels_) + " texels, past the device's " +
                               std::to_string(limit) + " (maxTexelBufferElements)"));
  buffer_ = Buffer(device, texels_ * texelBytes(format),
                   VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT |
                       VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   use);
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer_.handle();
  info.format = format;
  info.offset = 0;
  info.range = VK_WHOLE_SIZE;
  VK_CHECK(vkCreateBufferView(device_, &info, nullptr, &view_));
}

TexelBuffer& TexelBuffer::operator=(TexelBuffer&& o) noexcept {
  if (this != &o) {
    release();
    device_ = std::exchange(o.device_, VK_NULL_HANDLE);
    buffer_ = std::move(o.buffer_);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    texels_ = std::exchange(o.texels_, 0);
  }
  return *this;
}

TexelBuffer::~TexelBuffer() { release(); }

void TexelBuffer::release() {
  if (view_) vkDestroyBufferView(device_, view_, nullptr);
  view_ = VK_NULL_HANDLE;
  buffer_ = Buffer();
}

} // namespace btfx::engine
