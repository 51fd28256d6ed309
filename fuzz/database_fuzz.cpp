// The raw BTF database reader (format/btf_database.h): the input as a file, opened, then every polygon
// read (version 3: its presence and each texture as the renderer reads them, then the whole record). Run once as given, then with its checksums recomputed (the header's over header and mesh, and
// each record's, where the sizes the header claims divide the file), so that mutations reach the mesh and
// the records behind them. Header layout: format/FORMATS.md.
#include <cstring>
#include <vector>

#include "format/btf_database.h"
#include "format/crc32.h"
#include "fuzz/fuzz_target.h"

namespace {

constexpr size_t kHeader = 128, kHeaderCrc = 124, kPolygonsAt = 44, kVerticesAt = 48;

uint32_t word(const std::vector<uint8_t>& b, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

void putCrc(std::vector<uint8_t>& b, size_t at, uint32_t crc) { std::memcpy(b.data() + at, &crc, 4); }

std::span<const std::byte> bytesOf(const std::vector<uint8_t>& b, size_t from, size_t count) {
  return std::as_bytes(std::span(b).subspan(from, count));
}

// The input with every checksum it can locate recomputed.
std::vector<uint8_t> withChecksums(std::vector<uint8_t> b) {
  if (b.size() < kHeader) return b;
  const uint64_t polygons = word(b, kPolygonsAt), mesh = (uint64_t(word(b, kVerticesAt)) + polygons) * 12;
  if (mesh > b.size() - kHeader) return b;
  putCrc(b, kHeaderCrc, btfx::format::crc32(bytesOf(b, kHeader, mesh), btfx::format::crc32(bytesOf(b, 0, kHeaderCrc))));
  const uint64_t records = b.size() - kHeader - mesh;
  if (polygons == 0 || records % polygons != 0 || records / polygons < 4) return b;
  const uint64_t record = records / polygons;
  for (uint64_t p = 0, at = kHeader + mesh; p < polygons; ++p, at += record)
    putCrc(b, at + record - 4, btfx::format::crc32(bytesOf(b, at, record - 4)));
  return b;
}

void readAll(const std::vector<uint8_t>& bytes) {
  try {
    const std::filesystem::path path = btfx::fuzz::writeScratch("fuzz.btfdb", bytes);
    btfx::Result<btfx::format::DatabaseReader> reader = btfx::format::DatabaseReader::open(path);
    if (!reader) return;
    btfx::format::DatabaseReader& r = reader.value();
    for (size_t p = 0; p < r.info().polygonCount(); ++p) {
      // The renderer's readers (version 3: parts of records, each by its own checksum), then the whole record.
      if (r.readsParts() && r.presence(p))
        for (size_t t = 0; t < r.info().grid.textures(); ++t) (void)r.texture(p, t);
      if (!r.read(p)) break;
    }
  } catch (const btfx::Failure&) {
  }
}

} // namespace

BTFX_FUZZ_TARGET(database)(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> given(data, data + size);
  readAll(given);
  if (const std::vector<uint8_t> fixed = withChecksums(given); fixed != given) readAll(fixed);
  return 0;
}
