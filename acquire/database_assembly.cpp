#include "acquire/database_assembly.h"

#include <algorithm>

namespace btfx::acquire {

PolygonBatch::PolygonBatch(const format::Grid& grid, size_t channels, bool alpha, size_t capacity)
    : grid_(grid), channels_(channels), first_(0), count_(0), hasAlpha_(alpha),
      values_(capacity * channels * grid.textures() * grid.texels, 0),
      alpha_(alpha ? capacity * grid.textures() * grid.texels : 0, 255), present_(capacity * grid.textures(), 0) {}

void PolygonBatch::reset(size_t first, size_t count) {
  first_ = first;
  count_ = count;
  const size_t T = grid_.textures(), n = grid_.texels;
  std::fill(values_.begin(), values_.begin() + ptrdiff_t(count * channels_ * T * n), uint8_t(0));
  if (hasAlpha_) std::fill(alpha_.begin(), alpha_.begin() + ptrdiff_t(count * T * n), uint8_t(255));
  std::fill(present_.begin(), present_.begin() + ptrdiff_t(count * T), uint8_t(0));
}

void PolygonBatch::write(size_t k, format::DatabaseWriter& writer) const {
  const size_t T = grid_.textures(), n = grid_.texels;
  writer.writeCodes(std::span(present_.data() + k * T, T), std::span(values_.data() + k * channels_ * T * n, channels_ * T * n),
                    hasAlpha_ ? std::span(alpha_.data() + k * T * n, T * n) : std::span<const uint8_t>());
}

size_t PolygonBatch::bytesPerPolygon(const format::Grid& grid, size_t channels, bool alpha) {
  return grid.textures() * (grid.texels * (channels + (alpha ? 1 : 0)) + 1);
}

size_t PolygonBatch::polygonsForBudget(size_t budgetBytes, const format::Grid& grid, size_t channels, bool alpha) {
  return std::max<size_t>(1, budgetBytes / bytesPerPolygon(grid, channels, alpha));
}

format::Mesh databaseMesh(const capture::Mesh& mesh) {
  format::Mesh out;
  out.positions.reserve(mesh.positions.size() * 3);
  for (const capture::Vec3& p : mesh.positions) out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
  out.indices.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) out.indices.insert(out.indices.end(), {t[0], t[1], t[2]});
  return out;
}

} // namespace btfx::acquire
