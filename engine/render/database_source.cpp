#include "engine/render/database_source.h"

#include <algorithm>
#include <cstring>

#include "engine/vk/device.h"

namespace btfx::engine {

DatabaseTextureSource::DatabaseTextureSource(const std::filesystem::path& path)
    : reader_(std::make_unique<format::DatabaseReader>(format::DatabaseReader::open(path).take())) {}

std::array<double, 4> DatabaseTextureSource::stepDegrees() const {
  const float* s = reader_->info().stepDegrees;
  return {s[0], s[1], s[2], s[3]};
}

format::PolygonTextures DatabaseTextureSource::readRecord(uint32_t polygon) {
  format::PolygonTextures p = reader_->read(polygon).take();
  ++recordsRead_;
  bytesRead_ += format::recordSize(reader_->info());
  presence_.try_emplace(polygon, p.present);
  return p;
}

bool DatabaseTextureSource::present(uint32_t polygon, uint32_t texture) {
  auto it = presence_.find(polygon);
  if (it == presence_.end()) {
    readRecord(polygon);
    it = presence_.find(polygon);
  }
  return it->second[texture] != 0;
}

void DatabaseTextureSource::record(Frame& frame, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) {
  if (requests.empty()) return;
  const format::Grid& g = grid();
  const size_t channels = this->channels(), texels = g.texels, textures = g.textures();
  const size_t colours = std::min<size_t>(channels, BTFX_CACHE_COLOURS), floats = TexelBuffer::kFloatsPerTexel;
  const size_t bytesPerTexture = floats * texels * sizeof(float);
  const BufferRange staging = frame.allocate(requests.size() * bytesPerTexture);
  auto* out = static_cast<float*>(staging.mapped);

  // One read per polygon: requests sorted by polygon, each polygon's record read once.
  std::vector<size_t> order(requests.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return requests[a].polygon < requests[b].polygon; });
  std::vector<VkBufferCopy> copies;
  copies.reserve(requests.size());
  format::PolygonTextures record;
  uint32_t loaded = ~0u;
  for (size_t i : order) {
    const gpu::DecodeRequest& r = requests[i];
    if (r.polygon != loaded) record = readRecord(r.polygon), loaded = r.polygon;
    const size_t texture = size_t(r.view) * g.lights() + r.light;
    // The cache's RGBA texels (shaders/layout.h): colour in xyz, alpha in w (1: a record without alpha is opaque).
    float* texture4 = out + i * floats * texels;
    for (size_t t = 0; t < texels; ++t) {
      float* texel = texture4 + t * floats;
      for (size_t c = 0; c < 3; ++c) texel[c] = c < colours ? record.values[(c * textures + texture) * texels + t] : 0.0f;
      texel[3] = record.alpha.empty() ? 1.0f : record.alpha[texture * texels + t];
    }
    copies.push_back({staging.offset + VkDeviceSize(i * bytesPerTexture), VkDeviceSize(r.slot) * bytesPerTexture, bytesPerTexture});
  }
  vkCmdCopyBuffer(frame.cmd(), staging.buffer, cache.buffer().handle(), uint32_t(copies.size()), copies.data());
}

} // namespace btfx::engine
