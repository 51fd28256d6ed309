#pragma once
// VK_CHECK stays on in release builds: a failed Vulkan call throws btfx::Failure(Runtime) naming the
// call, the file, the line and the VkResult.
#include <string>

#include <vulkan/vulkan.h>

#include "base/error.h"

namespace btfx::engine {

const char* vkResultName(VkResult result);
[[noreturn]] void throwVkFailure(VkResult result, const char* call, const char* file, int line);
// vkAllocateMemory, with a failure that names the size asked for and what it was for ("a 16384 x 16384
// colour target"): out of memory is the user's to fix by asking for less, not a source line.
VkDeviceMemory allocateMemory(VkDevice device, const VkMemoryAllocateInfo& info, const std::string& what);
// The same failure for a call that commits memory (lavapipe's vkBind*Memory may be where it runs out).
void checkMemory(VkResult result, VkDeviceSize bytes, const std::string& what);

} // namespace btfx::engine

#define VK_CHECK(call)                                                                  \
  do {                                                                                  \
    VkResult btfxVkResult_ = (call);                                                    \
    if (btfxVkResult_ != VK_SUCCESS)                                                    \
      ::btfx::engine::throwVkFailure(btfxVkResult_, #call, __FILE__, __LINE__);         \
  } while (0)
