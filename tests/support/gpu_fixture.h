#pragma once
// Every GPU test runs on a device with the Khronos validation layer on; any message the layer reports,
// including those at device destruction, fails the test.
#include <doctest/doctest.h>

#include <memory>

#include "engine/vk/device.h"

namespace btfx::test {

class GpuFixture {
public:
  GpuFixture() : log_(std::make_shared<engine::ValidationLog>()) {
    engine::DeviceOptions options;
    options.validation = true;
    options.log = log_;
    auto result = engine::Device::create(options);
    if (!result) FAIL("no Vulkan device for GPU tests: " << result.error().describe());
    device_ = std::move(result).take();
  }
  ~GpuFixture() {
    device_.reset();
    CHECK_MESSAGE(log_->count.load() == 0, "Vulkan validation reported messages (printed above on stderr)");
  }
  GpuFixture(const GpuFixture&) = delete;
  GpuFixture& operator=(const GpuFixture&) = delete;

  const engine::Device& device() const { return *device_; }

private:
  std::shared_ptr<engine::ValidationLog> log_;
  std::unique_ptr<engine::Device> device_;
};

} // namespace btfx::test
