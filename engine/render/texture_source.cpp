#include "engine/render/texture_source.h"

#include <algorithm>

#include "engine/vk/device.h"

namespace btfx::engine {
namespace {

// A model's header, mesh and presence without its tensors.
std::unique_ptr<format::Model> infoOf(const format::Model& model) {
  auto info = std::make_unique<format::Model>();
  info->grid = model.grid;
  info->channels = model.channels;
  info->colourSpace = model.colourSpace;
  std::copy(std::begin(model.stepDegrees), std::end(model.stepDegrees), info->stepDegrees);
  info->viewElevationStartDeg = model.viewElevationStartDeg;
  info->lightElevationStartDeg = model.lightElevationStartDeg;
  info->mesh = model.mesh;
  info->presence = model.presence;
  return info;
}

} // namespace

ModelTextureSource::ModelTextureSource(const Device& device, std::unique_ptr<format::ModelFile> file)
    : file_(std::move(file)), info_(&file_->info()), gpuModel_(device, *file_), decode_(device) {}

ModelTextureSource::ModelTextureSource(const Device& device, const format::Model& model)
    : info_owned_(infoOf(model)), info_(info_owned_.get()), gpuModel_(device, model), decode_(device) {}

std::array<double, 4> ModelTextureSource::stepDegrees() const {
  return {info_->stepDegrees[0], info_->stepDegrees[1], info_->stepDegrees[2], info_->stepDegrees[3]};
}

void ModelTextureSource::record(Frame& frame, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) {
  if (requests.empty()) return;
  std::vector<uint32_t> polygons(requests.size());
  std::transform(requests.begin(), requests.end(), polygons.begin(), [](const gpu::DecodeRequest& r) { return r.polygon; });
  gpuModel_.ensure(polygons); // what the compute pass reads, on the GPU before it is recorded
  const BufferRange uploaded = frame.upload(requests.data(), requests.size_bytes());
  decode_.record(frame.cmd(), gpuModel_, uploaded.descriptor(), uint32_t(requests.size()), cache);
}

} // namespace btfx::engine
