#include "engine/vk/device.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/vk/vk_check.h"

namespace btfx::engine {

bool validationFeatureRequested(const char* feature) {
  const char* v = std::getenv("BTFX_VALIDATION");
  if (!v) return false;
  const std::string list = std::string(",") + v + ",";
  return list.find(std::string(",") + feature + ",") != std::string::npos;
}

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                             VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static_cast<Device*>(user)->onValidationMessage(data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;
}

bool hasLayer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const auto& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

// The features btfx relies on; every one is present on lavapipe (Mesa 22.3) and on current desktop GPUs.
struct FeatureChain {
  VkPhysicalDeviceFeatures2 core{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  VkPhysicalDeviceVulkan11Features v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  FeatureChain() {
    core.pNext = &v11;
    v11.pNext = &v12;
    v12.pNext = &v13;
  }
  FeatureChain(const FeatureChain&) = delete;
};

// Fills `wanted` with the required features and returns the names of those `have` lacks.
std::string missingFeatures(const FeatureChain& have, FeatureChain& wanted) {
  std::string missing;
  auto need = [&](VkBool32 supported, VkBool32& enable, const char* name) {
    if (supported) enable = VK_TRUE;
    else missing += std::string(missing.empty() ? "" : ", ") + name;
  };
  need(have.core.features.shaderInt16, wanted.core.features.shaderInt16, "shaderInt16");
  need(have.v11.storageBuffer16BitAccess, wanted.v11.storageBuffer16BitAccess, "storageBuffer16BitAccess");
  need(have.v12.scalarBlockLayout, wanted.v12.scalarBlockLayout, "scalarBlockLayout");
  need(have.v12.bufferDeviceAddress, wanted.v12.bufferDeviceAddress, "bufferDeviceAddress");
  need(have.v12.shaderFloat16, wanted.v12.shaderFloat16, "shaderFloat16");
  need(have.v12.storageBuffer8BitAccess, wanted.v12.storageBuffer8BitAccess, "storageBuffer8BitAccess");
  need(have.v13.dynamicRendering, wanted.v13.dynamicRendering, "dynamicRendering");
  need(have.v13.synchronization2, wanted.v13.synchronization2, "synchronization2");
  // glslang 12 emits LocalSizeId for vulkan1.3 targets; maintenance4 makes that valid.
  need(have.v13.maintenance4, wanted.v13.maintenance4, "maintenance4");
  return missing;
}

} // namespace

void Device::onValidationMessage(const char* message) {
  log_->count.fetch_add(1);
  std::fprintf(stderr, "[vulkan validation] %s\n", message);
  std::lock_guard lock(log_->mutex);
  log_->messages.emplace_back(message);
}

Result<std::unique_ptr<Device>> Device::create(const DeviceOptions& options) {
  std::unique_ptr<Device> d(new Device());
  d->log_ = options.log ? options.log : std::make_shared<ValidationLog>();

  uint32_t apiVersion = 0;
  if (vkEnumerateInstanceVersion(&apiVersion) != VK_SUCCESS || apiVersion < VK_API_VERSION_1_3)
    return runtimeError("no Vulkan 1.3 loader found: install libvulkan1 and mesa-vulkan-drivers (./setup.sh does)");

  std::vector<const char*> layers;
  std::vector<const char*> extensions(options.windowExtensions.begin(), options.windowExtensions.end());
  if (options.validation) {
    if (!hasLayer(kValidationLayer))
      return runtimeError(std::string("the Vulkan validation layer ") + kValidationLayer +
                          " was asked for but is not installed (package vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "btfx";
  app.pEngineName = "btfx";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = debugCallback;
  messengerInfo.pUserData = d.get();

  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instanceInfo.pApplicationInfo = &app;
  instanceInfo.enabledLayerCount = uint32_t(layers.size());
  instanceInfo.ppEnabledLayerNames = layers.data();
  instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
  instanceInfo.ppEnabledExtensionNames = extensions.data();
  if (options.validation) instanceInfo.pNext = &messengerInfo; // also reports instance creation itself
  // Synchronisation validation (hazards between commands and frames) and GPU-assisted validation
  // (out-of-bounds descriptor access inside shaders), on request.
  std::vector<VkValidationFeatureEnableEXT> enables;
  if (options.synchronizationValidation) enables.push_back(VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT);
  if (options.gpuAssistedValidation) enables.push_back(VK_VALIDATION_FEATURE_ENABLE_GPU_ASSISTED_EXT);
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = uint32_t(enables.size());
  features.pEnabledValidationFeatures = enables.data();
  if (options.validation && !enables.empty()) {
    features.pNext = instanceInfo.pNext;
    instanceInfo.pNext = &features;
  }
  if (VkResult r = vkCreateInstance(&instanceInfo, nullptr, &d->instance_); r != VK_SUCCESS)
    return runtimeError(std::string("vkCreateInstance failed with ") + vkResultName(r) +
                        ": no usable Vulkan driver (install mesa-vulkan-drivers for lavapipe, or set VK_DRIVER_FILES)");

  if (options.validation) {
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(d->instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!createMessenger) return runtimeError("VK_EXT_debug_utils is not available with the validation layer");
    VK_CHECK(createMessenger(d->instance_, &messengerInfo, nullptr, &d->messenger_));
  }

  uint32_t count = 0;
  vkEnumeratePhysicalDevices(d->instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> physicals(count);
  vkEnumeratePhysicalDevices(d->instance_, &count, physicals.data());
  if (physicals.empty())
    return runtimeError("no Vulkan device found: install mesa-vulkan-drivers (lavapipe, a CPU driver) or a GPU driver");

  // Prefer a discrete GPU, then an integrated one, then anything (lavapipe is a CPU device).
  auto rank = [](VkPhysicalDevice p) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(p, &props);
    if (props.apiVersion < VK_API_VERSION_1_3) return -1;
    switch (props.deviceType) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 2;
    default: return 1;
    }
  };
  int best = -1;
  for (VkPhysicalDevice p : physicals)
    if (rank(p) > best) best = rank(p), d->physical_ = p;
  if (best < 0) return runtimeError("no Vulkan 1.3 device found (lavapipe from Mesa 22 or later has 1.3)");
  vkGetPhysicalDeviceProperties(d->physical_, &d->properties_);
  vkGetPhysicalDeviceMemoryProperties(d->physical_, &d->memory_);

  uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d->physical_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(d->physical_, &familyCount, families.data());
  bool found = false;
  for (uint32_t i = 0; i < familyCount && !found; ++i)
    if ((families[i].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) ==
        (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT))
      d->queueFamily_ = i, found = true;
  if (!found) return runtimeError(d->name() + " has no queue with both graphics and compute");

  FeatureChain have, wanted;
  vkGetPhysicalDeviceFeatures2(d->physical_, &have.core);
  if (std::string missing = missingFeatures(have, wanted); !missing.empty())
    return runtimeError(d->name() + " lacks Vulkan features btfx needs: " + missing);

  // Push descriptors: passes bind their few buffers per draw without descriptor pools (lavapipe: 32).
  std::vector<const char*> deviceExtensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  if (!options.windowExtensions.empty()) {
    deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    d->presentable_ = true;
  }
  // Host memory imported as device memory, where the device has it: a mapped model file is read in place
  // (engine/render/gpu_model.h).
  uint32_t available = 0;
  vkEnumerateDeviceExtensionProperties(d->physical_, nullptr, &available, nullptr);
  std::vector<VkExtensionProperties> extensionList(available);
  vkEnumerateDeviceExtensionProperties(d->physical_, nullptr, &available, extensionList.data());
  for (const VkExtensionProperties& e : extensionList)
    if (std::string(e.extensionName) == VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME) {
      deviceExtensions.push_back(VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME);
      VkPhysicalDeviceExternalMemoryHostPropertiesEXT host{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_MEMORY_HOST_PROPERTIES_EXT};
      VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
      properties.pNext = &host;
      vkGetPhysicalDeviceProperties2(d->physical_, &properties);
      d->hostImportAlignment_ = host.minImportedHostPointerAlignment;
    }

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = d->queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  deviceInfo.pNext = &wanted.core;
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = uint32_t(deviceExtensions.size());
  deviceInfo.ppEnabledExtensionNames = deviceExtensions.data();
  VK_CHECK(vkCreateDevice(d->physical_, &deviceInfo, nullptr, &d->device_));
  vkGetDeviceQueue(d->device_, d->queueFamily_, 0, &d->queue_);
  d->cmdPushDescriptorSet =
      reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(d->device_, "vkCmdPushDescriptorSetKHR"));
  if (!d->cmdPushDescriptorSet) return runtimeError(d->name() + " lacks VK_KHR_push_descriptor");
  if (d->hostImportAlignment_)
    d->getMemoryHostPointerProperties = reinterpret_cast<PFN_vkGetMemoryHostPointerPropertiesEXT>(
        vkGetDeviceProcAddr(d->device_, "vkGetMemoryHostPointerPropertiesEXT"));
  if (!d->getMemoryHostPointerProperties) d->hostImportAlignment_ = 0;

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = d->queueFamily_;
  VK_CHECK(vkCreateCommandPool(d->device_, &poolInfo, nullptr, &d->commandPool_));
  return d;
}

Device::~Device() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    vkDestroyCommandPool(device_, commandPool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

uint32_t Device::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) const {
  for (int pass = 0; pass < 2; ++pass) {
    const VkMemoryPropertyFlags want = pass == 0 ? required | preferred : required;
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
      if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  throw Failure(runtimeError(name() + " has no memory type with the properties asked for"));
}

VkCommandBuffer Device::beginOneShot() const {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = commandPool_;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd;
  VK_CHECK(vkAllocateCommandBuffers(device_, &info, &cmd));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (const VkResult r = vkBeginCommandBuffer(cmd, &begin); r != VK_SUCCESS) {
    vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
    throwVkFailure(r, "vkBeginCommandBuffer", __FILE__, __LINE__);
  }
  return cmd;
}

void Device::abandonOneShot(VkCommandBuffer cmd) const {
  vkEndCommandBuffer(cmd);
  vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
}

void Device::endOneShot(VkCommandBuffer cmd) const {
  VkResult r = vkEndCommandBuffer(cmd);
  VkFence fence = VK_NULL_HANDLE;
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (r == VK_SUCCESS) r = vkCreateFence(device_, &fenceInfo, nullptr, &fence);
  if (r != VK_SUCCESS) {
    vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
    throwVkFailure(r, "vkEndCommandBuffer/vkCreateFence", __FILE__, __LINE__);
  }
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  r = vkQueueSubmit2(queue_, 1, &submit, fence);
  if (r == VK_SUCCESS) r = vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
  if (r != VK_SUCCESS) throwVkFailure(r, "vkQueueSubmit2/vkWaitForFences", __FILE__, __LINE__);
}

void Device::throwOnValidationMessages() const {
  if (const uint32_t n = validationMessageCount(); n != 0)
    throw Failure(runtimeError(std::to_string(n) + " Vulkan validation messages"));
}

} // namespace btfx::engine
