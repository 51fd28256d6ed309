#include "engine/render/database_source.h"

#include <algorithm>
#include <cstring>

#include "base/parallel.h"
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
  presence_.try_emplace(polygon, p.present);
  return p;
}

bool DatabaseTextureSource::present(uint32_t polygon, uint32_t texture) {
  auto it = presence_.find(polygon);
  if (it == presence_.end()) {
    if (reader_->readsParts()) presence_.try_emplace(polygon, reader_->presence(polygon).take());
    else readRecord(polygon);
    it = presence_.find(polygon);
    ++recordsRead_;
  }
  return it->second[texture] != 0;
}

void DatabaseTextureSource::willPlan(std::span<const uint8_t> visible) {
  if (!reader_->readsParts()) return; // whole records: read as planning asks
  std::vector<uint32_t> wanted;
  for (uint32_t p = 0; p < mesh().triangleCount(); ++p)
    if ((visible.empty() || visible[p]) && !presence_.count(p)) wanted.push_back(p);
  if (wanted.size() < 64) return; // a few: as planning asks
  std::vector<std::vector<uint8_t>> flags(wanted.size());
  parallelFor(wanted.size(), size_t(8), [&](size_t i) { flags[i] = reader_->presence(wanted[i]).take(); });
  for (size_t i = 0; i < wanted.size(); ++i) presence_.emplace(wanted[i], std::move(flags[i]));
  recordsRead_ += wanted.size();
}

void DatabaseTextureSource::record(Frame& frame, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) {
  if (requests.empty()) return;
  const format::Grid& g = grid();
  const size_t channels = this->channels(), texels = g.texels, textures = g.textures();
  const size_t colours = std::min<size_t>(channels, BTFX_CACHE_COLOURS), floats = TexelBuffer::kFloatsPerTexel;
  const size_t bytesPerTexture = floats * texels * sizeof(float);
  const BufferRange staging = frame.allocate(requests.size() * bytesPerTexture);
  auto* out = static_cast<float*>(staging.mapped);

  // The cache's RGBA texels (shaders/layout.h): colour in xyz, alpha in w (1: a record without alpha is opaque);
  // channel c of the texture at values[c * stride].
  const auto fill = [&](size_t i, const float* values, size_t stride, const float* alpha) {
    float* texture4 = out + i * floats * texels;
    for (size_t t = 0; t < texels; ++t) {
      float* texel = texture4 + t * floats;
      for (size_t c = 0; c < 3; ++c) texel[c] = c < colours ? values[c * stride + t] : 0.0f;
      texel[3] = alpha ? alpha[t] : 1.0f;
    }
  };
  std::vector<VkBufferCopy> copies(requests.size());
  for (size_t i = 0; i < requests.size(); ++i)
    copies[i] = {staging.offset + VkDeviceSize(i * bytesPerTexture), VkDeviceSize(requests[i].slot) * bytesPerTexture, bytesPerTexture};
  if (reader_->readsParts()) {
    // Each texture by itself, several reads in flight: on a cold page cache each part is a read from disk,
    // and the disk serves many at once. Frames of a few textures stay on this thread.
    constexpr size_t kReadThreads = 8, kAlone = 64;
    parallelFor(requests.size(), requests.size() < kAlone ? size_t(1) : kReadThreads, [&](size_t i) {
      const gpu::DecodeRequest& r = requests[i];
      const format::TextureSamples one = reader_->texture(r.polygon, size_t(r.view) * g.lights() + r.light).take();
      fill(i, one.values.data(), texels, one.alpha.empty() ? nullptr : one.alpha.data());
    });
  } else {
    // One read per polygon: requests sorted by polygon, each polygon's record read once.
    std::vector<size_t> order(requests.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return requests[a].polygon < requests[b].polygon; });
    format::PolygonTextures record;
    uint32_t loaded = ~0u;
    for (size_t i : order) {
      const gpu::DecodeRequest& r = requests[i];
      if (r.polygon != loaded) record = readRecord(r.polygon), loaded = r.polygon;
      const size_t texture = size_t(r.view) * g.lights() + r.light;
      fill(i, record.values.data() + texture * texels, textures * texels, record.alpha.empty() ? nullptr : record.alpha.data() + texture * texels);
    }
  }
  vkCmdCopyBuffer(frame.cmd(), staging.buffer, cache.buffer().handle(), uint32_t(copies.size()), copies.data());
}

} // namespace btfx::engine
