#include <doctest/doctest.h>

#include "engine/vk/buffer.h"
#include "support/gpu_fixture.h"

using namespace btfx;

TEST_CASE("the device comes up headless with validation and the features btfx needs") {
  test::GpuFixture gpu;
  const engine::Device& device = gpu.device();
  CHECK(device.validation());
  CHECK_FALSE(device.presentable()); // headless: no swapchain, no window system
  CHECK(device.properties().apiVersion >= VK_API_VERSION_1_3);
  CHECK((device.cmdPushDescriptorSet != nullptr));
  MESSAGE("device: " << device.name());
}

TEST_CASE("a validation error is caught and counted") {
  // Proves the harness can fail: an invalid call must reach the log. The fixture is not used because
  // this test wants the message.
  auto log = std::make_shared<engine::ValidationLog>();
  {
    engine::DeviceOptions options;
    options.validation = true;
    options.log = log;
    auto device = engine::Device::create(options).take();
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0; // VUID-VkBufferCreateInfo-size-00912: size must be greater than 0
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    if (vkCreateBuffer(device->handle(), &info, nullptr, &buffer) == VK_SUCCESS) vkDestroyBuffer(device->handle(), buffer, nullptr);
  }
  CHECK(log->count.load() >= 1);
  std::lock_guard lock(log->mutex);
  REQUIRE_FALSE(log->messages.empty());
  CHECK(log->messages[0].find("00912") != std::string::npos);
}

TEST_CASE("synchronisation validation, when asked for, reports a hazard that plain validation does not") {
  // Two fills of one buffer with no barrier between them: a write-after-write hazard.
  auto hazards = [](bool sync) {
    auto log = std::make_shared<engine::ValidationLog>();
    {
      engine::DeviceOptions options;
      options.validation = true;
      options.synchronizationValidation = sync;
      options.gpuAssistedValidation = false;
      options.log = log;
      auto device = engine::Device::create(options).take();
      engine::Buffer buffer(*device, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryUse::DeviceLocal);
      device->submitAndWait([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, buffer.handle(), 0, 256, 1);
        vkCmdFillBuffer(cmd, buffer.handle(), 0, 256, 2);
      });
    }
    std::lock_guard lock(log->mutex);
    size_t found = 0;
    for (const std::string& m : log->messages) found += m.find("WRITE_AFTER_WRITE") != std::string::npos;
    return found;
  };
  CHECK(hazards(false) == 0);
  CHECK(hazards(true) >= 1);
}

TEST_CASE("buffers map, write and move without double frees") {
  test::GpuFixture gpu;
  const float values[4] = {1, 2, 3, 4};
  engine::Buffer a = engine::makeStorageBuffer<float>(gpu.device(), values);
  engine::Buffer b = std::move(a);
  CHECK(a.handle() == VK_NULL_HANDLE);
  REQUIRE(b.view<float>().size() == 4);
  CHECK(b.view<float>()[2] == 3.0f);
}
