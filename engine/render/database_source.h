#pragma once
// A raw BTF database (format/btf_database.h) as a texture source: the uncompressed reference the
// compressed models are compared against, drawn by the same decode-path fragment pass. Only what a frame
// references is read: a polygon's presence flags when the frame first needs them (kept, 1 byte per
// texture), and each texture that must fill a cache slot, each part checked by its own checksum (a
// version 2 database: the whole record, for either); the requested textures go to the cache through a
// staging buffer and a copy.
#include <memory>
#include <unordered_map>
#include <vector>

#include "format/btf_database.h"
#include "engine/render/texture_source.h"

namespace btfx::engine {

class DatabaseTextureSource final : public TextureSource {
public:
  // Failure(Input) naming the file if the database cannot be opened or a record is corrupt (when read).
  explicit DatabaseTextureSource(const std::filesystem::path& path);
  const format::Mesh& mesh() const override { return reader_->info().mesh; }
  const format::Grid& grid() const override { return reader_->info().grid; }
  uint32_t channels() const override { return reader_->info().channels; }
  bool hasAlpha() const override { return reader_->info().hasAlpha; }
  std::array<double, 4> stepDegrees() const override;
  std::array<double, 2> elevationStarts() const override {
    return {reader_->info().viewElevationStartDeg, reader_->info().lightElevationStartDeg};
  }
  bool hasMissing() const override { return true; }
  bool present(uint32_t polygon, uint32_t texture) override;
  void willPlan(std::span<const uint8_t> visible) override;
  void record(Frame& frame, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) override;
  // Polygons whose presence was read so far (a measure of what the frames needed).
  size_t recordsRead() const { return recordsRead_; }
  // Bytes of the file read so far.
  uint64_t bytesRead() const { return reader_->bytesRead(); }

private:
  format::PolygonTextures readRecord(uint32_t polygon);

  std::unique_ptr<format::DatabaseReader> reader_;
  std::unordered_map<uint32_t, std::vector<uint8_t>> presence_; // polygon -> present[texture]
  size_t recordsRead_ = 0;
};

} // namespace btfx::engine
