#pragma once
// Compute and graphics pipelines whose descriptor-set layout (set 0, push descriptors) and push-constant
// range come from the shaders' own SPIR-V. Graphics pipelines use dynamic rendering, so a pass can draw
// into any frame whose attachments have the pipeline's formats (the hook for composing with other meshes).
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <vulkan/vulkan.h>

namespace btfx::engine {

class Device;
class Shader;

struct GraphicsState {
  std::vector<VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  bool depthTest = true;
  // Straight-alpha "over" blending of colour (src alpha, 1 - src alpha); the frame's alpha accumulates
  // coverage (1, 1 - src alpha). Off: the fragment replaces what is there.
  bool alphaBlend = false;
  // Adds the colour, weighted by its alpha, to what is there (src alpha, 1), keeping the frame's alpha,
  // with no depth writes: a second light's contribution over a surface already drawn. Wins over alphaBlend.
  bool additiveBlend = false;
  // Values of the fragment shader's specialisation constants 0, 1, ... (32-bit each; empty: its defaults).
  std::vector<uint32_t> fragmentConstants;
};

// What one binding is bound to: a buffer (storage or uniform buffer), a buffer view (uniform or
// storage texel buffer) or an image with its sampler (a combined image sampler, Texture::descriptor());
// implicit from each, so a call lists them in binding order.
struct BindingResource {
  BindingResource(const VkDescriptorBufferInfo& b) : buffer(b) {} // NOLINT(google-explicit-constructor)
  BindingResource(VkBufferView v) : texelView(v) {}               // NOLINT(google-explicit-constructor)
  BindingResource(const VkDescriptorImageInfo& i) : image(i) {}   // NOLINT(google-explicit-constructor)
  VkDescriptorBufferInfo buffer{};
  VkBufferView texelView = VK_NULL_HANDLE;
  VkDescriptorImageInfo image{};
};

class Pipeline {
public:
  // pushConstantBytes must equal the size of the C++ struct the shaders declare (from shaders/layout.h).
  static Pipeline compute(const Device& device, const Shader& shader, uint32_t pushConstantBytes);
  static Pipeline graphics(const Device& device, const Shader& vertex, const Shader& fragment, const GraphicsState& state,
                           uint32_t pushConstantBytes);
  ~Pipeline();
  Pipeline(Pipeline&& o) noexcept;
  Pipeline& operator=(Pipeline&&) = delete;
  Pipeline(const Pipeline&) = delete;

  void bind(VkCommandBuffer cmd) const;
  // Binds buffers, texel views and sampled images to bindings 0, 1, 2, ... in order; the count and each
  // kind must match the shaders' bindings.
  void pushBuffers(VkCommandBuffer cmd, std::initializer_list<BindingResource> resources) const;
  template <typename T>
  void pushConstants(VkCommandBuffer cmd, const T& value) const {
    pushConstantBytes(cmd, &value, sizeof(T));
  }
  // Compute only: the workgroup size the shader declares.
  uint32_t localSizeX() const { return localSize_[0]; }
  uint32_t localSizeY() const { return localSize_[1]; }

private:
  Pipeline(const Device& device, VkPipelineBindPoint bindPoint) : device_(&device), bindPoint_(bindPoint) {}
  void makeLayout(std::initializer_list<const Shader*> shaders, uint32_t pushConstantBytes);
  void pushConstantBytes(VkCommandBuffer cmd, const void* data, uint32_t size) const;

  const Device* device_;
  VkPipelineBindPoint bindPoint_;
  std::vector<VkDescriptorType> bindingTypes_;
  VkShaderStageFlags stages_ = 0;
  uint32_t pushBytes_ = 0;
  uint32_t localSize_[3] = {1, 1, 1};
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

} // namespace btfx::engine
