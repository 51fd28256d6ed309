#pragma once
// Assembling polygon-major database records from image-major sampling, in memory-bounded batches: a
// batch holds every texture of polygons [first, first + count) as 8-bit codes (the database's sample
// format) and is written polygon by polygon with format's DatabaseWriter. When one batch holds every
// polygon it is filled straight from the images; otherwise it is filled from the texture stage's spill
// file (texture_spill.h), so that every image is decoded once whatever the budget.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "capture/geometry/mesh.h"
#include "format/btf_database.h"

namespace btfx::acquire {

class PolygonBatch {
public:
  // Holds up to capacity polygons; reset() picks the polygons of the next batch.
  PolygonBatch(const format::Grid& grid, size_t channels, bool alpha, size_t capacity);
  // Polygons [first, first + count), count <= capacity: every texture missing, alpha 1. The memory is
  // reused from batch to batch (touched once, not allocated again).
  void reset(size_t first, size_t count);
  size_t first() const { return first_; }
  size_t count() const { return count_; }
  // The Nt codes of polygon first + k, one channel, one texture.
  uint8_t* values(size_t k, size_t channel, size_t texture) {
    return values_.data() + ((k * channels_ + channel) * grid_.textures() + texture) * grid_.texels;
  }
  uint8_t* alpha(size_t k, size_t texture) { return alpha_.data() + (k * grid_.textures() + texture) * grid_.texels; }
  void setPresent(size_t k, size_t texture) { present_[k * grid_.textures() + texture] = 1; }
  bool present(size_t k, size_t texture) const { return present_[k * grid_.textures() + texture] != 0; }
  // Writes polygon first + k to the (U8) database straight from the batch's codes: missing textures'
  // samples and alpha are stored as 0.
  void write(size_t k, format::DatabaseWriter& writer) const;

  // Bytes a batch needs per polygon, and the polygons a budget holds (at least 1).
  static size_t bytesPerPolygon(const format::Grid& grid, size_t channels, bool alpha);
  static size_t polygonsForBudget(size_t budgetBytes, const format::Grid& grid, size_t channels, bool alpha);

private:
  format::Grid grid_;
  size_t channels_, first_, count_;
  bool hasAlpha_;
  std::vector<uint8_t> values_, alpha_, present_;
};

// The database's mesh (positions as floats, triangle i = polygon i).
format::Mesh databaseMesh(const capture::Mesh& mesh);

} // namespace btfx::acquire
