#pragma once
// The compute pass that decodes exactly the requested (polygon, view sample, light sample) textures of
// a GpuModel into slots of a texture cache: RGBA texels, the first three colour channels and alpha
// (shaders/layout.h, engine/vk/texel_buffer.h). Decoding only what a frame
// references is how btfx models only what a scene needs.
#include <span>
#include <vector>

#include "engine/vk/buffer.h"
#include "engine/vk/pipeline.h"
#include "engine/vk/shader.h"
#include "engine/vk/texel_buffer.h"
#include "shaders/layout.h"

namespace btfx::engine {

class Device;
class GpuModel;

class ModelDecodePass {
public:
  explicit ModelDecodePass(const Device& device);
  // Records the dispatch into cmd; `requests` and `cache` must stay alive until it has run. Requests
  // out of the model's range are a Runtime error (checked here, on the CPU).
  void record(VkCommandBuffer cmd, const GpuModel& model, const VkDescriptorBufferInfo& requests, uint32_t requestCount,
              const TexelBuffer& cache) const;
  // Uploads the requests, decodes, waits and reads the cache back as [slot][channel][texel] floats over
  // the cached channels (up to three colour channels, then alpha when the model has it): for tests and tools.
  std::vector<float> decode(const GpuModel& model, std::span<const gpu::DecodeRequest> requests) const;

private:
  const Device* device_;
  Shader shader_;
  Pipeline pipeline_;
};

} // namespace btfx::engine
