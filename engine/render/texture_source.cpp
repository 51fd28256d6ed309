#include "engine/render/texture_source.h"

#include "engine/vk/device.h"

namespace btfx::engine {

ModelTextureSource::ModelTextureSource(const Device& device, const format::Model& model)
    : device_(&device), model_(&model), gpuModel_(device, model), decode_(device) {}

std::array<double, 4> ModelTextureSource::stepDegrees() const {
  return {model_->stepDegrees[0], model_->stepDegrees[1], model_->stepDegrees[2], model_->stepDegrees[3]};
}

void ModelTextureSource::record(VkCommandBuffer cmd, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) {
  if (requests.empty()) return;
  const size_t bytes = requests.size_bytes();
  if (requests_.size() < bytes) requests_ = Buffer(*device_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
  requests_.write(requests.data(), bytes);
  decode_.record(cmd, gpuModel_, requests_, uint32_t(requests.size()), cache);
}

} // namespace btfx::engine
