#pragma once
// A VkBuffer with its own memory. Host-visible buffers stay mapped for their lifetime; on lavapipe every
// memory type is host-visible, so uploads are memcpy. Move-only; destroyed in the destructor.
#include <cstddef>
#include <span>
#include <utility>

#include <vulkan/vulkan.h>

namespace btfx::engine {

class Device;

enum class MemoryUse { DeviceLocal, Upload, Readback };

class Buffer {
public:
  Buffer() = default;
  // Throws Failure(Runtime) if the device cannot make it. size 0 is rounded up to 4 bytes.
  Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
  // A buffer over host memory the caller keeps mapped for the buffer's lifetime (VK_EXT_external_memory_host:
  // `host` and `size` multiples of Device::hostImportAlignment(), which must not be 0). mapped() is `host`.
  static Buffer importHost(const Device& device, void* host, VkDeviceSize size, VkBufferUsageFlags usage);
  ~Buffer();
  Buffer(Buffer&& o) noexcept { *this = std::move(o); }
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; } // null unless host-visible
  template <typename T>
  std::span<T> view() const { return {static_cast<T*>(mapped_), size_t(size_ / sizeof(T))}; }
  // Copies bytes into a mapped buffer at offset; the range must fit.
  void write(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  VkDescriptorBufferInfo descriptor() const { return {buffer_, 0, VK_WHOLE_SIZE}; }
  // The buffer's device address; it must have been made with VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT.
  VkDeviceAddress address() const;

private:
  void create(const Device& device, VkBufferUsageFlags usage, MemoryUse use);
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

// Records a global memory barrier (synchronization2) from one stage and access to another.
void recordMemoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                         VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);
// Makes compute-shader writes visible to host reads after the submission's fence.
inline void recordComputeToHostBarrier(VkCommandBuffer cmd) {
  recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

// A host-visible storage buffer filled with `data`.
template <typename T>
Buffer makeStorageBuffer(const Device& device, std::span<const T> data) {
  Buffer b(device, data.size_bytes(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
  b.write(data.data(), data.size_bytes());
  return b;
}

} // namespace btfx::engine
