#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <iterator>

#include "format/btf_database.h"
#include "format/crc32.h"
#include "bench/synthetic_btf.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::format;
using namespace btfx::bench;
namespace fs = std::filesystem;

namespace {

DatabaseInfo smallInfo(size_t polygons, SampleFormat format, bool alpha) {
  DatabaseInfo info;
  info.grid = test::smallBtf().grid;
  info.format = format;
  info.hasAlpha = alpha;
  info.mesh = test::fanMesh(polygons);
  return info;
}

PolygonTextures polygon(size_t i, bool alpha) {
  PolygonTextures p = syntheticPolygon(test::smallBtf(), i);
  if (alpha) {
    p.alpha.resize(p.grid.textures() * p.grid.texels);
    for (size_t k = 0; k < p.alpha.size(); ++k) p.alpha[k] = float(k % 256) / 255.0f;
  }
  return p;
}

fs::path writeDb(const fs::path& path, size_t polygons, SampleFormat format, bool alpha) {
  DatabaseWriter w(path, smallInfo(polygons, format, alpha));
  for (size_t i = 0; i < polygons; ++i) w.write(polygon(i, alpha));
  w.commit();
  return path;
}

std::string slurp(const fs::path& p) {
  // Sized read: GCC 12 -O2 flags istreambuf_iterator with -Wnull-dereference.
  std::string s(fs::file_size(p), '\0');
  std::ifstream(p, std::ios::binary).read(s.data(), std::streamsize(s.size()));
  return s;
}
void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

} // namespace

TEST_CASE("a raw database round-trips, missing textures stay marked missing") {
  const fs::path dir = test::freshDir("btf_database");
  for (SampleFormat format : {SampleFormat::U8, SampleFormat::F32})
    for (bool alpha : {false, true}) {
      const fs::path path = writeDb(dir / "db.btfdb", 3, format, alpha);
      DatabaseReader r = DatabaseReader::open(path).take();
      CHECK(r.info().polygonCount() == 3);
      CHECK(r.info().mesh.indices == test::fanMesh(3).indices);
      for (size_t i = 0; i < 3; ++i) {
        const PolygonTextures want = polygon(i, alpha), got = r.read(i).take();
        CHECK(got.present == want.present);
        CHECK(got.values == want.values); // 8-bit synthetic data is exact in both formats
        if (alpha)
          for (size_t k = 0; k < got.alpha.size(); k += 97) CHECK(got.alpha[k] == doctest::Approx(want.alpha[k]).epsilon(1e-6));
      }
      CHECK_FALSE(r.read(3).ok());
    }
}

TEST_CASE("a U8 record written from codes has the bytes of the same record written from floats") {
  const fs::path dir = test::freshDir("btf_database_codes");
  for (bool alpha : {false, true}) {
    // From floats, with a missing texture's alpha 0 (the float writer stores alpha as given).
    const fs::path fromFloats = dir / "floats.btfdb";
    {
      DatabaseWriter w(fromFloats, smallInfo(3, SampleFormat::U8, alpha));
      for (size_t i = 0; i < 3; ++i) {
        PolygonTextures p = polygon(i, alpha);
        for (size_t t = 0; alpha && t < p.grid.textures(); ++t)
          if (!p.present[t]) std::fill_n(p.alpha.begin() + std::ptrdiff_t(t * p.grid.texels), p.grid.texels, 0.0f);
        w.write(p);
      }
      w.commit();
    }
    {
      DatabaseWriter w(dir / "codes.btfdb", smallInfo(3, SampleFormat::U8, alpha));
      for (size_t i = 0; i < 3; ++i) {
        const PolygonTextures p = polygon(i, alpha);
        std::vector<uint8_t> codes(p.values.size()), a(p.alpha.size());
        for (size_t k = 0; k < codes.size(); ++k) codes[k] = uint8_t(p.values[k] + 0.5f);
        for (size_t k = 0; k < a.size(); ++k) a[k] = uint8_t(p.alpha[k] * 255.0f + 0.5f);
        // A missing texture is stored as zeros, whatever its codes hold.
        const size_t T = p.grid.textures(), n = p.grid.texels;
        for (size_t t = 0; t < T; ++t)
          if (!p.present[t]) {
            for (size_t c = 0; c < p.channels; ++c) std::fill_n(codes.begin() + std::ptrdiff_t((c * T + t) * n), n, uint8_t(77));
            if (alpha) std::fill_n(a.begin() + std::ptrdiff_t(t * n), n, uint8_t(200));
          }
        w.writeCodes(p.present, codes, a);
      }
      w.commit();
    }
    CHECK(slurp(dir / "codes.btfdb") == slurp(fromFloats));
  }
  DatabaseWriter f32(dir / "f32.btfdb", smallInfo(1, SampleFormat::F32, false));
  const PolygonTextures p = polygon(0, false);
  CHECK_THROWS_AS(f32.writeCodes(p.present, std::vector<uint8_t>(p.values.size()), {}), Failure);
}

TEST_CASE("every truncated prefix of a raw database is rejected on open") {
  const fs::path dir = test::freshDir("btf_database_truncated");
  const std::string bytes = slurp(writeDb(dir / "db.btfdb", 2, SampleFormat::U8, false));
  const fs::path cut = dir / "cut.btfdb";
  // Every prefix up to the header and mesh, then a stride through the records, then the last bytes.
  for (size_t n = 0; n < bytes.size(); n += (n < 400 || n + 64 > bytes.size()) ? 1 : 61) {
    spit(cut, bytes.substr(0, n));
    const Result<DatabaseReader> r = DatabaseReader::open(cut);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().kind == ErrorKind::Input);
  }
}

TEST_CASE("corrupt, wrong-version and hostile raw databases give clear errors") {
  const fs::path dir = test::freshDir("btf_database_bad");
  const std::string good = slurp(writeDb(dir / "db.btfdb", 2, SampleFormat::U8, false));
  const fs::path bad = dir / "bad.btfdb";
  auto openWith = [&](size_t offset, char value) {
    std::string b = good;
    b[offset] = value;
    spit(bad, b);
    return DatabaseReader::open(bad);
  };
  SUBCASE("wrong magic") { CHECK(openWith(0, 'X').error().field == "magic"); }
  SUBCASE("wrong version") {
    const auto r = openWith(8, 9);
    CHECK(r.error().describe() == bad.string() + ": version: version 9 (this btfx reads 2 to 3; re-run `btfx acquire`)");
  }
  SUBCASE("hostile texel count: no huge allocation, a size error") { CHECK(openWith(27, char(0x7f)).error().field == "texel count"); }
  SUBCASE("hostile polygon count") { CHECK_FALSE(openWith(47, char(0x01)).ok()); }
  SUBCASE("flipped mesh byte fails the header checksum") {
    CHECK(openWith(130, char(good[130] ^ 0x40)).error().message.find("checksum") != std::string::npos);
  }
  SUBCASE("flipped sample byte fails that polygon's checksum only") {
    std::string b = good;
    b[b.size() - 20] ^= 0x01;
    spit(bad, b);
    DatabaseReader r = DatabaseReader::open(bad).take();
    CHECK(r.read(0).ok());
    CHECK(r.read(1).error().describe() == bad.string() + ": polygon 1: checksum mismatch (corrupt record)");
  }
  SUBCASE("a texel count that is not a triangle number n(n+1)/2") {
    CHECK(openWith(24, 27).error().message.find("not a triangle number") != std::string::npos);
  }
  SUBCASE("a non-zero reserved header byte") {
    CHECK(openWith(100, 1).error().describe() == bad.string() + ": header: reserved byte 100 is not zero");
  }
  SUBCASE("a missing texture whose samples are not zero (its record's checksum fixed)") {
    const DatabaseInfo info = smallInfo(2, SampleFormat::U8, false);
    const PolygonTextures p = polygon(1, false);
    const size_t t = size_t(std::find(p.present.begin(), p.present.end(), 0) - p.present.begin());
    REQUIRE(t < p.present.size());
    const size_t records = 128 + 12 * info.mesh.vertexCount() + 12 * info.mesh.triangleCount();
    const size_t recordBytes = (good.size() - records) / 2, start = records + recordBytes;
    std::string b = good;
    b[start + p.present.size() + t * p.grid.texels + 3] = 1; // present flags (216, 4-aligned), then channel 0
    const uint32_t crc = crc32(std::as_bytes(std::span(b.data() + start, recordBytes - 4)));
    std::memcpy(b.data() + start + recordBytes - 4, &crc, 4);
    spit(bad, b);
    DatabaseReader r = DatabaseReader::open(bad).take();
    CHECK(r.read(0).ok());
    CHECK(r.read(1).error().describe() ==
          bad.string() + ": polygon 1: texture " + std::to_string(t) + " is missing but its samples are not zero");
  }
  SUBCASE("trailing bytes") {
    spit(bad, good + "x");
    CHECK(DatabaseReader::open(bad).error().message == "trailing bytes after the last polygon");
  }
}

TEST_CASE("the writer refuses inconsistent polygons and leaves no file when abandoned") {
  const fs::path dir = test::freshDir("btf_database_writer");
  {
    DatabaseWriter w(dir / "db.btfdb", smallInfo(2, SampleFormat::U8, false));
    PolygonTextures p = polygon(0, false);
    p.present.pop_back();
    CHECK_THROWS_AS(w.write(p), Failure);
    w.write(polygon(0, false));
    CHECK_THROWS_AS(w.commit(), Failure); // one polygon short
  }
  CHECK_FALSE(fs::exists(dir / "db.btfdb"));
  CHECK(std::distance(fs::directory_iterator(dir), {}) == 0);
}

TEST_CASE("the lattice's first elevations round-trip, and bad ones are refused by writer and reader") {
  const fs::path dir = test::freshDir("btf_database_elevation");
  DatabaseInfo info = smallInfo(1, SampleFormat::U8, false);
  CHECK(info.viewElevationStartDeg == 0.0f); // the default rig's, so existing writers need no change
  CHECK(info.lightElevationStartDeg == -60.0f);
  info.lightElevationStartDeg = -30; // the small rig
  {
    DatabaseWriter w(dir / "db.btfdb", info);
    w.write(polygon(0, false));
    w.commit();
  }
  CHECK(DatabaseReader::open(dir / "db.btfdb").take().info().lightElevationStartDeg == -30.0f);
  CHECK(DatabaseReader::open(dir / "db.btfdb").take().info().viewElevationStartDeg == 0.0f);

  info.viewElevationStartDeg = 95;
  CHECK_THROWS_AS(DatabaseWriter(dir / "bad.btfdb", info), Failure);
  // A hostile header with a valid checksum: the reader names the field.
  std::string b = slurp(dir / "db.btfdb");
  const float hostile = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(b.data() + 72, &hostile, 4);
  const size_t meshBytes = 12 * info.mesh.vertexCount() + 12 * info.mesh.triangleCount();
  const auto* bytes = reinterpret_cast<const std::byte*>(b.data());
  const uint32_t crc = crc32(std::span(bytes + 128, meshBytes), crc32(std::span(bytes, 124)));
  std::memcpy(b.data() + 124, &crc, 4);
  spit(dir / "hostile.btfdb", b);
  CHECK(DatabaseReader::open(dir / "hostile.btfdb").error().field == "light elevation start");
}

TEST_CASE("a version 3 database reads a polygon's presence and single textures, each checked by its own checksum") {
  const fs::path dir = test::freshDir("btf_database_parts");
  for (SampleFormat format : {SampleFormat::U8, SampleFormat::F32})
    for (bool alpha : {false, true}) {
      const fs::path path = writeDb(dir / "db.btfdb", 3, format, alpha);
      DatabaseReader r = DatabaseReader::open(path).take();
      REQUIRE(r.readsParts());
      const PolygonTextures whole = r.read(1).take();
      const uint64_t afterWhole = r.bytesRead();
      CHECK(r.presence(1).take() == whole.present);
      const Grid& g = whole.grid;
      for (size_t t = 0; t < g.textures(); t += 7) {
        const TextureSamples one = r.texture(1, t).take();
        for (size_t c = 0; c < whole.channels; ++c)
          for (size_t i = 0; i < g.texels; ++i) CHECK(one.values[c * g.texels + i] == whole.values[(c * g.textures() + t) * g.texels + i]);
        CHECK(one.alpha.size() == (alpha ? g.texels : 0));
        for (size_t i = 0; i < one.alpha.size(); ++i) CHECK(one.alpha[i] == whole.alpha[t * g.texels + i]);
      }
      // A part reads a small share of the record.
      CHECK(r.bytesRead() - afterWhole < recordSize(r.info()) / 4);
    }
  // One sample of texture 5 of polygon 2 changed (the record's checksum fixed, as a hostile writer would): that
  // texture is refused by name; the others and the presence still read.
  const fs::path path = writeDb(dir / "db.btfdb", 3, SampleFormat::U8, false);
  const DatabaseInfo info = smallInfo(3, SampleFormat::U8, false);
  std::string b = slurp(path);
  const size_t records = 128 + 12 * info.mesh.vertexCount() + 12 * info.mesh.triangleCount(), record = recordSize(info);
  const size_t start = records + 2 * record, t = 5;
  const Grid& g = info.grid;
  b[start + (g.textures() + 3) / 4 * 4 + t * g.texels + 1] ^= 0x01; // channel 0 of texture t
  const uint32_t crc = crc32(std::as_bytes(std::span(b.data() + start, record - 4)));
  std::memcpy(b.data() + start + record - 4, &crc, 4);
  const fs::path bad = dir / "bad.btfdb";
  spit(bad, b);
  DatabaseReader r = DatabaseReader::open(bad).take();
  CHECK(r.texture(2, t).error().describe() == bad.string() + ": polygon 2: texture 5: checksum mismatch (corrupt record)");
  CHECK(r.texture(2, t + 1).ok());
  CHECK(r.presence(2).ok());
  CHECK(r.read(2).ok()); // the record's own checksum was fixed: a whole read does not see it
  // A present flag changed: the presence checksum refuses it.
  std::string p = slurp(path);
  p[start] ^= 0x01;
  spit(bad, p);
  DatabaseReader q = DatabaseReader::open(bad).take();
  CHECK(q.presence(2).error().message == "presence checksum mismatch (corrupt record)");
}
