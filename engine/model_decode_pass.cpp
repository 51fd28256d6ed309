#include "engine/model_decode_pass.h"

#include <algorithm>
#include <cstring>

#include "engine/device.h"
#include "engine/gpu_model.h"

namespace btfx::engine {

ModelDecodePass::ModelDecodePass(const Device& device)
    : device_(&device), shader_(device, "decode_model.comp"),
      pipeline_(Pipeline::compute(device, shader_, sizeof(gpu::ModelDecodeConstants))) {}

void ModelDecodePass::record(VkCommandBuffer cmd, const GpuModel& model, const Buffer& requests, uint32_t requestCount,
                             const Buffer& cache) const {
  const compress::Grid& g = model.grid();
  const gpu::ModelDecodeConstants constants{uint32_t(g.texels), model.stride(), uint32_t(g.views()),
                                            uint32_t(g.lightTheta), uint32_t(g.lightPhi), requestCount, model.factorsLo(),
                                            model.factorsHi()};
  pipeline_.bind(cmd);
  pipeline_.pushBuffers(cmd, {model.tensors().descriptor(), model.floats().descriptor(),
                              requests.descriptor(), cache.descriptor()});
  pipeline_.pushConstants(cmd, constants);
  vkCmdDispatch(cmd, (constants.texels + pipeline_.localSizeX() - 1) / pipeline_.localSizeX(), requestCount, 1);
}

std::vector<float> ModelDecodePass::decode(const GpuModel& model, std::span<const gpu::DecodeRequest> requests) const {
  const compress::Grid& g = model.grid();
  uint32_t slots = 0;
  for (const gpu::DecodeRequest& r : requests) {
    if (r.polygon >= model.polygons() || r.view >= g.views() || r.light >= g.lights())
      throw Failure(runtimeError("decode request out of the model's range"));
    slots = std::max(slots, r.slot + 1);
  }
  if (requests.empty()) return {};
  const size_t count = size_t(slots) * model.stride() * g.texels;
  Buffer requestBuffer = makeStorageBuffer(*device_, requests);
  Buffer cache(*device_, count * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback);
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    record(cmd, model, requestBuffer, uint32_t(requests.size()), cache);
    recordComputeToHostBarrier(cmd);
  });
  std::vector<float> out(count);
  std::memcpy(out.data(), cache.mapped(), count * sizeof(float));
  return out;
}

} // namespace btfx::engine
