#include "engine/vk/pipeline.h"

#include <algorithm>
#include <utility>

#include "engine/vk/device.h"
#include "engine/vk/shader.h"
#include "engine/vk/vk_check.h"

namespace btfx::engine {

void Pipeline::makeLayout(std::initializer_list<const Shader*> shaders, uint32_t pushConstantBytes) {
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  bool push = false;
  for (const Shader* s : shaders) {
    stages_ |= s->interface().stage;
    push |= s->interface().usesPushConstants;
    for (const ShaderBinding& b : s->interface().bindings) {
      auto it = std::find_if(bindings.begin(), bindings.end(), [&](auto& x) { return x.binding == b.binding; });
      if (it == bindings.end()) bindings.push_back({b.binding, b.type, 1, VkShaderStageFlags(s->interface().stage), nullptr});
      else if (it->descriptorType != b.type)
        throw Failure(runtimeError("shader " + s->name() + ": binding " + std::to_string(b.binding) +
                                   " has a different type in another stage"));
      else it->stageFlags |= s->interface().stage;
    }
  }
  std::sort(bindings.begin(), bindings.end(), [](auto& a, auto& b) { return a.binding < b.binding; });
  for (size_t i = 0; i < bindings.size(); ++i) {
    if (bindings[i].binding != i) throw Failure(runtimeError("shader bindings must be numbered 0, 1, 2, ... without gaps"));
    bindingTypes_.push_back(bindings[i].descriptorType);
  }
  if (push != (pushConstantBytes > 0))
    throw Failure(runtimeError("push-constant size given to the pipeline does not match the shaders' use of them"));
  pushBytes_ = pushConstantBytes;

  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  setInfo.bindingCount = uint32_t(bindings.size());
  setInfo.pBindings = bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(device_->handle(), &setInfo, nullptr, &setLayout_));

  VkPushConstantRange range{stages_, 0, pushConstantBytes};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout_;
  layoutInfo.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
  layoutInfo.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(device_->handle(), &layoutInfo, nullptr, &layout_));
}

Pipeline Pipeline::compute(const Device& device, const Shader& shader, uint32_t pushConstantBytes) {
  Pipeline p(device, VK_PIPELINE_BIND_POINT_COMPUTE);
  p.makeLayout({&shader}, pushConstantBytes);
  for (int i = 0; i < 3; ++i) p.localSize_[i] = shader.interface().localSize[size_t(i)];
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = shader.module();
  info.stage.pName = "main";
  info.layout = p.layout_;
  VK_CHECK(vkCreateComputePipelines(device.handle(), VK_NULL_HANDLE, 1, &info, nullptr, &p.pipeline_));
  return p;
}

Pipeline Pipeline::graphics(const Device& device, const Shader& vertex, const Shader& fragment, const GraphicsState& state,
                            uint32_t pushConstantBytes) {
  Pipeline p(device, VK_PIPELINE_BIND_POINT_GRAPHICS);
  p.makeLayout({&vertex, &fragment}, pushConstantBytes);

  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex.module();
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment.module();
  stages[1].pName = "main";
  std::vector<VkSpecializationMapEntry> entries(state.fragmentConstants.size());
  for (uint32_t i = 0; i < entries.size(); ++i) entries[i] = {i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)};
  const VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(),
                                            state.fragmentConstants.size() * sizeof(uint32_t), state.fragmentConstants.data()};
  if (!entries.empty()) stages[1].pSpecializationInfo = &specialization;

  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = state.cullMode;
  raster.frontFace = state.frontFace;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = state.depthTest && state.depthFormat != VK_FORMAT_UNDEFINED;
  depth.depthWriteEnable = depth.depthTestEnable && !state.additiveBlend;
  depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  std::vector<VkPipelineColorBlendAttachmentState> blends(state.colorFormats.size());
  for (auto& b : blends) {
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    if (state.additiveBlend) {
      b.blendEnable = VK_TRUE;
      b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
      b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
      b.colorBlendOp = VK_BLEND_OP_ADD;
      b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
      b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      b.alphaBlendOp = VK_BLEND_OP_ADD;
    } else if (state.alphaBlend) {
      b.blendEnable = VK_TRUE;
      b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
      b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      b.colorBlendOp = VK_BLEND_OP_ADD;
      b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      b.alphaBlendOp = VK_BLEND_OP_ADD;
    }
  }
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = uint32_t(blends.size());
  blend.pAttachments = blends.data();
  const VkDynamicState dynamics[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamics;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(state.colorFormats.size());
  rendering.pColorAttachmentFormats = state.colorFormats.data();
  rendering.depthAttachmentFormat = state.depthFormat;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = p.layout_;
  VK_CHECK(vkCreateGraphicsPipelines(device.handle(), VK_NULL_HANDLE, 1, &info, nullptr, &p.pipeline_));
  return p;
}

Pipeline::Pipeline(Pipeline&& o) noexcept
    : device_(o.device_), bindPoint_(o.bindPoint_), bindingTypes_(std::move(o.bindingTypes_)), stages_(o.stages_),
      pushBytes_(o.pushBytes_), setLayout_(std::exchange(o.setLayout_, VK_NULL_HANDLE)),
      layout_(std::exchange(o.layout_, VK_NULL_HANDLE)), pipeline_(std::exchange(o.pipeline_, VK_NULL_HANDLE)) {
  std::copy(std::begin(o.localSize_), std::end(o.localSize_), localSize_);
}

Pipeline::~Pipeline() {
  VkDevice d = device_->handle();
  if (pipeline_) vkDestroyPipeline(d, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
  if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
}

void Pipeline::bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, bindPoint_, pipeline_); }

void Pipeline::pushBuffers(VkCommandBuffer cmd, std::initializer_list<BindingResource> resources) const {
  if (resources.size() != bindingTypes_.size())
    throw Failure(runtimeError("pushBuffers: " + std::to_string(resources.size()) + " resources for " +
                               std::to_string(bindingTypes_.size()) + " shader bindings"));
  std::vector<VkWriteDescriptorSet> writes;
  uint32_t binding = 0;
  for (const BindingResource& r : resources) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = bindingTypes_[binding];
    const bool texel = w.descriptorType == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER ||
                       w.descriptorType == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    const bool sampled = w.descriptorType == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    if (texel != (r.texelView != VK_NULL_HANDLE) || sampled != (r.image.imageView != VK_NULL_HANDLE))
      throw Failure(runtimeError("pushBuffers: binding " + std::to_string(binding) + " needs a " +
                                 (texel ? "texel buffer view" : sampled ? "sampled image" : "buffer")));
    if (texel) w.pTexelBufferView = &r.texelView;
    else if (sampled) w.pImageInfo = &r.image;
    else w.pBufferInfo = &r.buffer;
    writes.push_back(w);
    ++binding;
  }
  device_->cmdPushDescriptorSet(cmd, bindPoint_, layout_, 0, uint32_t(writes.size()), writes.data());
}

void Pipeline::pushConstantBytes(VkCommandBuffer cmd, const void* data, uint32_t size) const {
  if (size != pushBytes_) throw Failure(runtimeError("push constants of the wrong size"));
  vkCmdPushConstants(cmd, layout_, stages_, 0, size, data);
}

} // namespace btfx::engine
