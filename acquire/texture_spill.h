#pragma once
// The texture stage's spill file, for captures whose textures do not fit the memory budget: every image
// is decoded once and its samples are written image-major to a temporary file beside the output, then
// read back one polygon batch at a time, polygon-major, for the database writer. (Without it, every
// batch decoded every image again: 3-4 decodes of each image at the default 2 GB on the default rig.)
//
// Layout: for each present texture, in the order the views reserve them, the records of the polygons
// its view can use, in polygon order. A record is one polygon's texels of one texture: channels x Nt
// codes, then Nt alpha codes where the database has alpha. So a batch of polygons is one contiguous
// read per texture, and a polygon the view cannot use takes no space. The file is removed when the
// TextureSpill is destroyed (and by the fault handlers, as every btfx temporary).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "base/temporary.h"

namespace btfx::acquire {

class TextureSpill {
public:
  // A spill beside output for `polygons` polygons and recordBytes a record.
  TextureSpill(const std::filesystem::path& output, size_t polygons, size_t recordBytes);
  ~TextureSpill();
  TextureSpill(const TextureSpill&) = delete;
  TextureSpill& operator=(const TextureSpill&) = delete;

  // Registers a view: usable[p] says whether polygon p has a record in this view's textures, and
  // `textures` lists them. Returns the view's index. Views are reserved one after another, before their
  // records are written; the file's layout depends only on this order (not on threads).
  size_t reserveView(std::span<const uint8_t> usable, std::span<const size_t> textures);
  // Polygons with a record in the view (its usable count).
  size_t viewPolygons(size_t view) const { return views_[view].rank.back(); }
  // Writes one texture's records: viewPolygons(view) x recordBytes, in polygon order. Thread-safe for
  // different textures. Throws Failure(Runtime) naming the file on a write error (a full disk).
  void write(size_t view, size_t texture, std::span<const uint8_t> records);

  // Reads back the records of polygons [first, first + count) of every texture: calls
  // sink(polygon, texture, record) for each polygon that has one, texture by texture.
  template <typename Sink>
  void readBatch(size_t first, size_t count, Sink&& sink);

  size_t recordBytes() const { return recordBytes_; }
  size_t bytesWritten() const { return end_; }
  const std::filesystem::path& path() const { return temp_.path(); }

private:
  struct View {
    std::vector<uint32_t> rank;    // rank[p]: usable polygons before p (P + 1 entries)
    std::vector<size_t> textures;  // the view's textures
    std::vector<uint64_t> offsets; // byte offset of each texture's records, as textures
  };
  void readRange(uint64_t offset, std::span<uint8_t> out);

  Temporary temp_;
  int fd_ = -1;
  size_t polygons_, recordBytes_;
  uint64_t end_ = 0;
  std::vector<View> views_;
  std::vector<uint8_t> buffer_;
};

template <typename Sink>
void TextureSpill::readBatch(size_t first, size_t count, Sink&& sink) {
  for (const View& v : views_) {
    const size_t lo = v.rank[first], hi = v.rank[first + count];
    if (hi == lo) continue;
    buffer_.resize((hi - lo) * recordBytes_);
    for (size_t i = 0; i < v.textures.size(); ++i) {
      readRange(v.offsets[i] + uint64_t(lo) * recordBytes_, buffer_);
      size_t r = 0;
      for (size_t p = first; p < first + count; ++p)
        if (v.rank[p + 1] != v.rank[p]) sink(p, v.textures[i], buffer_.data() + (r++) * recordBytes_);
    }
  }
}

} // namespace btfx::acquire
