#include "engine/render/model_decode_pass.h"

#include <algorithm>

#include "engine/vk/device.h"
#include "engine/render/gpu_model.h"

namespace btfx::engine {

ModelDecodePass::ModelDecodePass(const Device& device)
    : device_(&device), shader_(device, "decode_model.comp"),
      pipeline_(Pipeline::compute(device, shader_, sizeof(gpu::ModelDecodeConstants))) {}

void ModelDecodePass::record(VkCommandBuffer cmd, const GpuModel& model, const VkDescriptorBufferInfo& requests, uint32_t requestCount,
                             const TexelBuffer& cache) const {
  const format::Grid& g = model.grid();
  const gpu::ModelDecodeConstants constants{uint32_t(g.texels), model.stride(), uint32_t(g.views()),
                                            uint32_t(g.lightTheta), uint32_t(g.lightPhi), requestCount, model.factorsLo(),
                                            model.factorsHi(), model.channels(), model.colourSpace()};
  pipeline_.bind(cmd);
  pipeline_.pushBuffers(cmd, {model.tensors().descriptor(), model.floats().descriptor(),
                              requests, cache.view()});
  pipeline_.pushConstants(cmd, constants);
  const uint32_t lanes = (constants.texels + 3) / 4; // four texels a lane (decode_model.comp.glsl)
  vkCmdDispatch(cmd, (lanes + pipeline_.localSizeX() - 1) / pipeline_.localSizeX(), requestCount, 1);
}

std::vector<float> ModelDecodePass::decode(const GpuModel& model, std::span<const gpu::DecodeRequest> requests) const {
  const format::Grid& g = model.grid();
  uint32_t slots = 0;
  for (const gpu::DecodeRequest& r : requests) {
    if (r.polygon >= model.polygons() || r.view >= g.views() || r.light >= g.lights())
      throw Failure(runtimeError("decode request out of the model's range"));
    slots = std::max(slots, r.slot + 1);
  }
  if (requests.empty()) return {};
  Buffer requestBuffer = makeStorageBuffer(*device_, requests);
  const TexelBuffer cache(*device_, uint64_t(slots) * g.texels, MemoryUse::Readback, "decode");
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    record(cmd, model, requestBuffer.descriptor(), uint32_t(requests.size()), cache);
    recordComputeToHostBarrier(cmd);
  });
  const uint32_t colours = std::min(model.channels(), BTFX_CACHE_COLOURS), channels = colours + (model.hasAlpha() ? 1 : 0);
  const auto* texels = static_cast<const float*>(cache.buffer().mapped());
  std::vector<float> out(size_t(slots) * channels * g.texels);
  for (size_t s = 0; s < slots; ++s)
    for (uint32_t c = 0; c < channels; ++c)
      for (size_t t = 0; t < g.texels; ++t)
        out[(s * channels + c) * g.texels + t] =
            texels[(s * g.texels + t) * TexelBuffer::kFloatsPerTexel + (c < colours ? c : 3)];
  return out;
}

} // namespace btfx::engine
