#pragma once
// GPU timestamps at named points of one frame's command buffer, read back after the frame has finished:
// how long each pass took on the device (benchmarks; on lavapipe the GPU is the CPU's other threads).
// Inactive (every duration 0) where the device has no timestamps on its graphics queue.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace btfx::engine {

class Device;

class GpuTimer {
public:
  GpuTimer(const Device& device, uint32_t marks);
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  // Records the reset of every mark; outside any rendering, before the first mark of the frame.
  void reset(VkCommandBuffer cmd);
  // Records a timestamp once the work recorded before it has finished.
  void mark(VkCommandBuffer cmd, uint32_t index);
  // Milliseconds from mark i to mark i + 1, for each i; call after the frame's fence. Zeros if inactive.
  std::vector<double> intervalsMs() const;
  bool active() const { return pool_ != VK_NULL_HANDLE; }

private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t marks_;
  double nsPerTick_ = 1;
};

} // namespace btfx::engine
