#pragma once
// Frames in flight. Each frame owns a command buffer, a fence, an upload ring (host-visible memory that
// the frame's per-frame data is sub-allocated from, reused once the GPU has finished the frame) and a
// retire list (what the frame still uses: buffers replaced while it ran, work to do once it is done).
// begin() waits only for the frame `framesInFlight` back, so the CPU plans and records frame N + 1 while
// the GPU runs frame N; submit() does not wait. Nothing the GPU may still read is written or freed.
//
//   FrameContext frames(device);            // two frames in flight
//   Frame& f = frames.begin();              // waits for frame N - 2, retires it
//   BufferRange r = f.upload(data, bytes);  // valid until this frame retires
//   ... record into f.cmd() ...
//   frames.submit();                        // returns at once
//   frames.wait();                          // every submitted frame done (headless readback, teardown)
//
// Frames run on one queue in submission order; work that writes what an earlier frame reads (a texture
// cache slot, a coefficient buffer) still records the barrier that orders it after those reads.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/vk/buffer.h"

namespace btfx::engine {

class Device;

// A range of a host-visible buffer: where per-frame data was written.
struct BufferRange {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize offset = 0, size = 0;
  void* mapped = nullptr; // the range's first byte
  VkDescriptorBufferInfo descriptor() const { return {buffer, offset, size}; }
};

// Host-visible memory handed out front to back and reset as a whole: blocks grow as needed and stay.
class UploadRing {
public:
  UploadRing(const Device& device, VkBufferUsageFlags usage);
  // `bytes` (at least 4), its offset aligned to `alignment`.
  BufferRange allocate(VkDeviceSize bytes, VkDeviceSize alignment);
  void reset();
  VkDeviceSize capacity() const;

private:
  const Device* device_;
  VkBufferUsageFlags usage_;
  std::vector<Buffer> blocks_;
  size_t block_ = 0;
  VkDeviceSize used_ = 0;
};

class Frame {
public:
  VkCommandBuffer cmd() const { return cmd_; }
  uint64_t index() const { return index_; } // 0, 1, 2, ... in order of begin()
  // Copies `bytes` into this frame's ring (storage buffer, uniform buffer and transfer source usage,
  // aligned for each).
  BufferRange upload(const void* data, VkDeviceSize bytes);
  // Uninitialised space in this frame's ring, for the caller to fill before submit().
  BufferRange allocate(VkDeviceSize bytes);
  // Runs `fn` once the GPU has finished this frame (or when the context is destroyed).
  void retire(std::function<void()> fn) { retire_.push_back(std::move(fn)); }
  // Keeps `object` alive until the GPU has finished this frame.
  template <typename T>
  void keep(std::shared_ptr<T> object) {
    retire_.push_back([o = std::move(object)]() mutable { o.reset(); });
  }

private:
  friend class FrameContext;
  Frame(const Device& device, VkDeviceSize alignment);
  void runRetireList();
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  uint64_t index_ = 0;
  bool pending_ = false; // submitted, not yet retired
  VkDeviceSize alignment_;
  UploadRing ring_;
  std::vector<std::function<void()>> retire_;
};

class FrameContext {
public:
  explicit FrameContext(const Device& device, uint32_t framesInFlight = 2);
  ~FrameContext(); // waits for every submitted frame
  FrameContext(const FrameContext&) = delete;
  FrameContext& operator=(const FrameContext&) = delete;

  // Waits for the frame that last used this slot, retires it, and begins recording the next frame.
  Frame& begin();
  // Ends and submits the frame begun last; does not wait. The semaphores are for a swapchain.
  void submit(std::span<const VkSemaphoreSubmitInfo> wait = {}, std::span<const VkSemaphoreSubmitInfo> signal = {});
  // Waits for every submitted frame and retires them.
  void wait();

  uint32_t framesInFlight() const { return uint32_t(frames_.size()); }
  // Which of the framesInFlight() slots the frame begun last uses (per-frame objects of a caller).
  uint32_t slot() const { return uint32_t(current_ % frames_.size()); }
  // Host-visible bytes the rings hold, all frames.
  VkDeviceSize ringBytes() const;

private:
  void retire(Frame& frame);
  void destroy();
  const Device* device_;
  std::vector<std::unique_ptr<Frame>> frames_;
  uint64_t next_ = 0, current_ = 0;
  bool recording_ = false;
};

} // namespace btfx::engine
