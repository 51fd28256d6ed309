#include "engine/render/texture_source.h"

#include "engine/vk/device.h"

namespace btfx::engine {

ModelTextureSource::ModelTextureSource(const Device& device, const format::Model& model)
    : model_(&model), gpuModel_(device, model), decode_(device) {}

std::array<double, 4> ModelTextureSource::stepDegrees() const {
  return {model_->stepDegrees[0], model_->stepDegrees[1], model_->stepDegrees[2], model_->stepDegrees[3]};
}

void ModelTextureSource::record(Frame& frame, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) {
  if (requests.empty()) return;
  const BufferRange uploaded = frame.upload(requests.data(), requests.size_bytes());
  decode_.record(frame.cmd(), gpuModel_, uploaded.descriptor(), uint32_t(requests.size()), cache);
}

} // namespace btfx::engine
