#include "engine/vk/vk_check.h"

#include <cstdio>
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
  std::snprintf(size, sizeof size, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw Failure(runtimeError(std::string(r == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "out of device memory" : "out of host memory") +
                               ": " + size + " asked for " + what + " (ask for less: a smaller image or model)"));
  throw Failure(runtimeError("cannot allocate " + std::string(size) + " for " + what + ": " + vkResultName(r)));
}

VkDeviceMemory allocateMemory(VkDevice device, const VkMemoryAllocateInfo& info, const std::string& what) {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  checkMemory(vkAllocateMemory(device, &info, nullptr, &memory), info.allocationSize, what);
  return memory;
}

} // namespace btfx::engine
