#pragma once
// VK_CHECK stays on in release builds: a failed Vulkan call throws btfx::Failure(Runtime) naming the
// call, the file, the line and the VkResult.
#include <vulkan/vulkan.h>

#include "base/error.h"

namespace btfx::engine {

const char* vkResultName(VkResult result);
[[noreturn]] void throwVkFailure(VkResult result, const char* call, const char* file, int line);

} // namespace btfx::engine

#define VK_CHECK(call)                                                                  \
  do {                                                                                  \
    VkResult btfxVkResult_ = (call);                                                    \
    if (btfxVkResult_ != VK_SUCCESS)                                                    \
      ::btfx::engine::throwVkFailure(btfxVkResult_, #call, __FILE__, __LINE__);         \
  } while (0)
