// btfx device: which Vulkan device btfx would use, and whether the validation layer is available.
#include <cstdio>

#include "cli/command.h"
#include "engine/vk/device.h"

namespace btfx::cli {

Command addDeviceCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("device", "Show the Vulkan device btfx renders on (exit 1 if there is none)");
  auto validate = std::make_shared<bool>(false);
  app->add_flag("--validate", *validate, "Also create it with the Khronos validation layer");
  return {app, [validate] {
            engine::DeviceOptions options;
            options.validation = *validate;
            auto device = engine::Device::create(options).take();
            const auto& p = device->properties();
            std::printf("device: %s (Vulkan %u.%u.%u)%s\n", p.deviceName, VK_API_VERSION_MAJOR(p.apiVersion),
                        VK_API_VERSION_MINOR(p.apiVersion), VK_API_VERSION_PATCH(p.apiVersion),
                        device->validation() ? ", validation on" : "");
            std::printf("maxStorageBufferRange: %u bytes\n", p.limits.maxStorageBufferRange);
          }};
}

} // namespace btfx::cli
