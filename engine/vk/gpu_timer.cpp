#include "engine/vk/gpu_timer.h"

#include "engine/vk/device.h"
#include "engine/vk/vk_check.h"

namespace btfx::engine {

GpuTimer::GpuTimer(const Device& device, uint32_t marks) : device_(device.handle()), marks_(marks) {
  const VkPhysicalDeviceLimits& limits = device.properties().limits;
  if (!limits.timestampComputeAndGraphics || marks == 0) return;
  nsPerTick_ = double(limits.timestampPeriod);
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = marks;
  VK_CHECK(vkCreateQueryPool(device_, &info, nullptr, &pool_));
}

GpuTimer::~GpuTimer() {
  if (pool_) vkDestroyQueryPool(device_, pool_, nullptr);
}

void GpuTimer::reset(VkCommandBuffer cmd) {
  if (pool_) vkCmdResetQueryPool(cmd, pool_, 0, marks_);
}

void GpuTimer::mark(VkCommandBuffer cmd, uint32_t index) {
  if (pool_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, index);
}

std::vector<double> GpuTimer::intervalsMs() const {
  std::vector<double> out(marks_ > 0 ? marks_ - 1 : 0, 0.0);
  if (!pool_) return out;
  std::vector<uint64_t> ticks(marks_);
  VK_CHECK(vkGetQueryPoolResults(device_, pool_, 0, marks_, ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  for (size_t i = 0; i + 1 < ticks.size(); ++i) out[i] = double(ticks[i + 1] - ticks[i]) * nsPerTick_ * 1e-6;
  return out;
}

} // namespace btfx::engine
