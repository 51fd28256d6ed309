#include "engine/vk/frame_context.h"

#include <algorithm>
#include <cstring>

#include "base/error.h"
#include "engine/vk/device.h"
#include "engine/vk/vk_check.h"

namespace btfx::engine {

UploadRing::UploadRing(const Device& device, VkBufferUsageFlags usage) : device_(&device), usage_(usage) {}

BufferRange UploadRing::allocate(VkDeviceSize bytes, VkDeviceSize alignment) {
  bytes = std::max<VkDeviceSize>(bytes, 4);
  for (;; ++block_, used_ = 0) {
    if (block_ == blocks_.size()) {
      // A new block: at least 1 MiB, and twice the last one, so a growing frame settles in few blocks.
      const VkDeviceSize last = blocks_.empty() ? 0 : blocks_.back().size();
      blocks_.emplace_back(*device_, std::max({bytes, VkDeviceSize(1) << 20, 2 * last}), usage_, MemoryUse::Upload);
    }
    const VkDeviceSize offset = (used_ + alignment - 1) / alignment * alignment;
    Buffer& b = blocks_[block_];
    if (offset + bytes <= b.size()) {
      used_ = offset + bytes;
      return {b.handle(), offset, bytes, static_cast<std::byte*>(b.mapped()) + offset};
    }
  }
}

void UploadRing::reset() { block_ = 0, used_ = 0; }

VkDeviceSize UploadRing::capacity() const {
  VkDeviceSize n = 0;
  for (const Buffer& b : blocks_) n += b.size();
  return n;
}

Frame::Frame(const Device& device, VkDeviceSize alignment)
    : alignment_(alignment), ring_(device, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT) {}

BufferRange Frame::allocate(VkDeviceSize bytes) { return ring_.allocate(bytes, alignment_); }

BufferRange Frame::upload(const void* data, VkDeviceSize bytes) {
  const BufferRange r = allocate(bytes);
  if (bytes) std::memcpy(r.mapped, data, size_t(bytes));
  return r;
}

void Frame::runRetireList() {
  // Moved out first: a retire function may add work to a later frame, never to this list.
  std::vector<std::function<void()>> list = std::move(retire_);
  retire_.clear();
  for (auto& fn : list) fn();
  ring_.reset();
}

FrameContext::FrameContext(const Device& device, uint32_t framesInFlight) : device_(&device) {
  if (framesInFlight == 0) throw Failure(runtimeError("FrameContext: zero frames in flight"));
  const VkPhysicalDeviceLimits& limits = device.properties().limits;
  const VkDeviceSize alignment =
      std::max<VkDeviceSize>({16, limits.minStorageBufferOffsetAlignment, limits.minUniformBufferOffsetAlignment});
  for (uint32_t i = 0; i < framesInFlight; ++i) {
    frames_.push_back(std::unique_ptr<Frame>(new Frame(device, alignment)));
    Frame& f = *frames_.back();
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = device.commandPool();
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    try {
      VK_CHECK(vkAllocateCommandBuffers(device.handle(), &info, &f.cmd_));
      VK_CHECK(vkCreateFence(device.handle(), &fenceInfo, nullptr, &f.fence_));
    } catch (...) {
      destroy(); // what was made so far
      throw;
    }
  }
}

FrameContext::~FrameContext() { destroy(); }

void FrameContext::destroy() {
  if (recording_) vkEndCommandBuffer(frames_[slot()]->cmd_);
  for (auto& f : frames_) {
    if (f->pending_) vkWaitForFences(device_->handle(), 1, &f->fence_, VK_TRUE, UINT64_MAX);
    f->pending_ = false;
    f->runRetireList();
    if (f->fence_) vkDestroyFence(device_->handle(), f->fence_, nullptr);
    if (f->cmd_) vkFreeCommandBuffers(device_->handle(), device_->commandPool(), 1, &f->cmd_);
    f->fence_ = VK_NULL_HANDLE, f->cmd_ = VK_NULL_HANDLE;
  }
  frames_.clear();
  recording_ = false;
}

void FrameContext::retire(Frame& f) {
  if (f.pending_) {
    VK_CHECK(vkWaitForFences(device_->handle(), 1, &f.fence_, VK_TRUE, UINT64_MAX));
    f.pending_ = false;
  }
  f.runRetireList();
}

Frame& FrameContext::begin() {
  if (recording_) throw Failure(runtimeError("FrameContext::begin: the previous frame was not submitted"));
  current_ = next_++;
  Frame& f = *frames_[slot()];
  retire(f);
  VK_CHECK(vkResetFences(device_->handle(), 1, &f.fence_));
  VK_CHECK(vkResetCommandBuffer(f.cmd_, 0));
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(f.cmd_, &info));
  f.index_ = current_;
  recording_ = true;
  return f;
}

void FrameContext::submit(std::span<const VkSemaphoreSubmitInfo> wait, std::span<const VkSemaphoreSubmitInfo> signal) {
  if (!recording_) throw Failure(runtimeError("FrameContext::submit: no frame was begun"));
  Frame& f = *frames_[slot()];
  recording_ = false;
  VK_CHECK(vkEndCommandBuffer(f.cmd_));
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = f.cmd_;
  VkSubmitInfo2 submitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submitInfo.waitSemaphoreInfoCount = uint32_t(wait.size());
  submitInfo.pWaitSemaphoreInfos = wait.data();
  submitInfo.commandBufferInfoCount = 1;
  submitInfo.pCommandBufferInfos = &cmdInfo;
  submitInfo.signalSemaphoreInfoCount = uint32_t(signal.size());
  submitInfo.pSignalSemaphoreInfos = signal.data();
  VK_CHECK(vkQueueSubmit2(device_->queue(), 1, &submitInfo, f.fence_));
  f.pending_ = true;
}

void FrameContext::wait() {
  for (auto& f : frames_) retire(*f);
}

VkDeviceSize FrameContext::ringBytes() const {
  VkDeviceSize n = 0;
  for (const auto& f : frames_) n += f->ring_.capacity();
  return n;
}

} // namespace btfx::engine
