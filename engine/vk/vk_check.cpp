#include "engine/vk/vk_check.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace btfx::engine {

const char* vkResultName(VkResult result) {
  switch (result) {
#define BTFX_CASE(x) \
  case x: return #x;
    BTFX_CASE(VK_SUCCESS)
    BTFX_CASE(VK_NOT_READY)
    BTFX_CASE(VK_TIMEOUT)
    BTFX_CASE(VK_INCOMPLETE)
    BTFX_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    BTFX_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    BTFX_CASE(VK_ERROR_INITIALIZATION_FAILED)
    BTFX_CASE(VK_ERROR_DEVICE_LOST)
    BTFX_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    BTFX_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    BTFX_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    BTFX_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    BTFX_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    BTFX_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    BTFX_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    BTFX_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    BTFX_CASE(VK_SUBOPTIMAL_KHR)
    BTFX_CASE(VK_ERROR_SURFACE_LOST_KHR)
#undef BTFX_CASE
  default: return "VkResult(other)";
  }
}

void throwVkFailure(VkResult result, const char* call, const char* file, int line) {
  throw Failure(runtimeError(std::string(call) + " failed with " + vkResultName(result) + " (" + std::to_string(int(result)) +
                             ") at " + file + ":" + std::to_string(line)));
}

void checkMemory(VkResult r, VkDeviceSize bytes, const std::string& what) {
  if (r == VK_SUCCESS) return;
  char size[64];
  if (bytes < (1u << 20)) std::snprintf(size, sizeof size, "%llu bytes", static_cast<unsigned long long>(bytes));
  else std::snprintf(size, sizeof size, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw Failure(runtimeError(std::string(r == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "out of device memory" : "out of host memory") +
                               ": " + size + " asked for " + what + " (ask for less: a smaller image or model)"));
  throw Failure(runtimeError("cannot allocate " + std::string(size) + " for " + what + ": " + vkResultName(r)));
}

namespace {

// Test hook: BTFX_FAIL_ALLOCATION=N makes the N-th device allocation of the process (from 1) fail as
// out of device memory, so that tests can check a failure at any point of a frame ends the run cleanly.
bool injectedFailure() {
  static const long failAt = [] {
    const char* v = std::getenv("BTFX_FAIL_ALLOCATION");
    return v ? std::strtol(v, nullptr, 10) : 0L;
  }();
  static std::atomic<long> count{0};
  return failAt > 0 && ++count == failAt;
}

} // namespace

VkDeviceMemory allocateMemory(VkDevice device, const VkMemoryAllocateInfo& info, const std::string& what) {
  if (injectedFailure()) checkMemory(VK_ERROR_OUT_OF_DEVICE_MEMORY, info.allocationSize, what);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  checkMemory(vkAllocateMemory(device, &info, nullptr, &memory), info.allocationSize, what);
  return memory;
}

} // namespace btfx::engine
