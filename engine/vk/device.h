#pragma once
// The Vulkan instance, physical device, logical device, one queue and a command pool.
// Headless by default: no surface extension, no window system. With validation on, every message the
// layer reports is printed to stderr and counted; tests fail on a non-zero count.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "base/error.h"

namespace btfx::engine {

#ifdef NDEBUG
inline constexpr bool kValidationByDefault = false;
#else
inline constexpr bool kValidationByDefault = true;
#endif

// Validation messages, shared so that they can still be read after the device is gone (vkDestroyDevice
// reports leaked objects).
struct ValidationLog {
  std::atomic<uint32_t> count{0};
  std::mutex mutex;
  std::vector<std::string> messages;
};

// True where BTFX_VALIDATION lists `feature` (comma-separated).
bool validationFeatureRequested(const char* feature);

struct DeviceOptions {
  bool validation = kValidationByDefault;
  std::shared_ptr<ValidationLog> log; // made by create() when null
  // With validation: synchronisation validation and GPU-assisted validation. Both default to the
  // environment variable BTFX_VALIDATION ("sync", "gpu", or "sync,gpu"), so that a test can turn them on
  // for any command.
  bool synchronizationValidation = validationFeatureRequested("sync");
  bool gpuAssistedValidation = validationFeatureRequested("gpu");
  // Instance extensions a window system needs (from glfwGetRequiredInstanceExtensions); when non-empty the
  // device also enables VK_KHR_swapchain.
  std::vector<const char*> windowExtensions;
};

class Device {
public:
  // No Vulkan loader, no device, or a device without the features btfx needs: a Runtime Error that says
  // what is missing and how to get it.
  static Result<std::unique_ptr<Device>> create(const DeviceOptions& options = {});
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkDevice handle() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  VkCommandPool commandPool() const { return commandPool_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string name() const { return properties_.deviceName; }
  bool validation() const { return messenger_ != VK_NULL_HANDLE; }
  bool presentable() const { return presentable_; }
  // VK_KHR_push_descriptor's entry point, loaded at creation.
  PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;
  // VK_EXT_external_memory_host (lavapipe has it): host memory imported as device memory, at pointers and
  // sizes that are multiples of hostImportAlignment(); 0 where the device cannot.
  VkDeviceSize hostImportAlignment() const { return hostImportAlignment_; }
  PFN_vkGetMemoryHostPointerPropertiesEXT getMemoryHostPointerProperties = nullptr;

  // Memory type index with all `required` flags (and `preferred` ones if any type has them).
  uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred = 0) const;

  // Records with `record`, submits, and waits for the queue: for uploads, readbacks and tests.
  template <typename Record>
  void submitAndWait(Record&& record) const;

  // Validation messages so far (errors, warnings, and performance warnings).
  uint32_t validationMessageCount() const { return log_->count.load(); }
  // Throws Failure(Runtime) "N Vulkan validation messages" if the layer reported any: a command's last step.
  void throwOnValidationMessages() const;
  std::shared_ptr<ValidationLog> validationLog() const { return log_; }

  // Called by the layer's callback; public for that reason only.
  void onValidationMessage(const char* message);

private:
  Device() = default;
  VkCommandBuffer beginOneShot() const;
  // Submits, waits and frees the command buffer (also when submitting fails).
  void endOneShot(VkCommandBuffer cmd) const;
  // Frees a command buffer whose recording threw, without submitting it.
  void abandonOneShot(VkCommandBuffer cmd) const;

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkDeviceSize hostImportAlignment_ = 0;
  VkPhysicalDeviceMemoryProperties memory_{};
  bool presentable_ = false;

  std::shared_ptr<ValidationLog> log_;
};

template <typename Record>
void Device::submitAndWait(Record&& record) const {
  VkCommandBuffer cmd = beginOneShot();
  try {
    record(cmd);
  } catch (...) {
    abandonOneShot(cmd);
    throw;
  }
  endOneShot(cmd);
}

} // namespace btfx::engine
