#pragma once
// SPIR-V shader modules, loaded from the build's SPIR-V folder, with the layout read back from the code:
// descriptor bindings of set 0, push-constant use and the compute workgroup size. Nothing about a
// shader's interface is written twice.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace btfx::engine {

class Device;

struct ShaderBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
};

struct ShaderInterface {
  VkShaderStageFlagBits stage = VK_SHADER_STAGE_COMPUTE_BIT;
  std::vector<ShaderBinding> bindings; // set 0 only; btfx shaders use one set
  bool usesPushConstants = false;
  std::array<uint32_t, 3> localSize{1, 1, 1};
};

// Parses SPIR-V words. Throws Failure(Runtime) naming `name` on a malformed module or a set other than 0.
ShaderInterface reflectSpirv(const std::vector<uint32_t>& words, const std::string& name);

// Where compiled shaders live: $BTFX_SPIRV_DIR if set, else the build tree's folder.
std::filesystem::path spirvDirectory();

class Shader {
public:
  // Loads <spirvDirectory()>/<name>.spv (name like "lit_mesh.vert"). A missing file is a Runtime error
  // that names it.
  Shader(const Device& device, const std::string& name);
  ~Shader();
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;

  VkShaderModule module() const { return module_; }
  const ShaderInterface& interface() const { return interface_; }
  const std::string& name() const { return name_; }

private:
  VkDevice device_;
  std::string name_;
  VkShaderModule module_ = VK_NULL_HANDLE;
  ShaderInterface interface_;
};

} // namespace btfx::engine
