#include "engine/render/decode_pass.h"

#include <cstring>

#include "engine/vk/buffer.h"
#include "engine/vk/device.h"
#include "shaders/layout.h"

namespace btfx::engine {

DecodePass::DecodePass(const Device& device)
    : device_(&device), shader_(device, "decode_terms.comp"),
      pipeline_(Pipeline::compute(device, shader_, sizeof(gpu::DecodeConstants))) {}

std::vector<float> DecodePass::decode(const DecodeProblem& p) const {
  if (p.basis.size() != size_t(p.terms) * p.texels || p.coefficients.size() != size_t(p.conditions) * p.terms ||
      p.dc.size() != p.conditions)
    throw Failure(runtimeError("DecodePass::decode: array sizes do not match the problem's counts"));
  const Device& device = *device_;
  Buffer basis = makeStorageBuffer(device, p.basis);
  Buffer coefficients = makeStorageBuffer(device, p.coefficients);
  Buffer dc = makeStorageBuffer(device, p.dc);
  const size_t outCount = size_t(p.conditions) * p.texels;
  Buffer out(device, outCount * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback);

  const gpu::DecodeConstants constants{p.texels, p.terms, p.conditions, 0};
  device.submitAndWait([&](VkCommandBuffer cmd) {
    pipeline_.bind(cmd);
    pipeline_.pushBuffers(cmd, {basis.descriptor(), coefficients.descriptor(), dc.descriptor(), out.descriptor()});
    pipeline_.pushConstants(cmd, constants);
    const uint32_t groupsX = (p.texels + pipeline_.localSizeX() - 1) / pipeline_.localSizeX();
    vkCmdDispatch(cmd, groupsX, p.conditions, 1);
    recordComputeToHostBarrier(cmd);
  });
  std::vector<float> result(outCount);
  std::memcpy(result.data(), out.mapped(), outCount * sizeof(float));
  return result;
}

} // namespace btfx::engine
