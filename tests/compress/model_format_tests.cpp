#include <doctest/doctest.h>

#include <cstring>

#include "compress/model_format.h"
#include "compress/polygon_compressor.h"
#include "test_data.h"

using namespace btfx;
using namespace btfx::compress;
namespace fs = std::filesystem;

namespace {

// Two polygons, three channels, methods mixed per polygon (the format allows a per-polygon choice).
Model smallModel() {
  const SyntheticBtfOptions data = test::smallBtf();
  Model m;
  m.grid = data.grid;
  m.channels = 3;
  m.mesh = test::fanMesh(2);
  for (size_t i = 0; i < 2; ++i) {
    const PolygonTextures p = syntheticPolygon(data, i);
    for (ModelChannel& c : compressPolygon(p, paperChannelOptions(i == 0 ? Method::Tpe3 : Method::Svd), "p"))
      m.tensors.push_back(std::move(c));
  }
  return m;
}

} // namespace

TEST_CASE("a model round-trips and decodes to the same samples") {
  const Model m = smallModel();
  const std::vector<std::byte> bytes = encodeModel(m);
  const Model back = decodeModel(bytes).take();
  REQUIRE(back.tensors.size() == m.tensors.size());
  CHECK(back.mesh.positions == m.mesh.positions);
  for (size_t i = 0; i < m.tensors.size(); ++i) {
    CHECK(back.tensors[i].method == m.tensors[i].method);
    CHECK(back.tensors[i].terms.q == m.tensors[i].terms.q);
    CHECK(back.tensors[i].dc.q == m.tensors[i].dc.q);
    CHECK(decodeModelChannel(back.grid, back.tensors[i]) == decodeModelChannel(m.grid, m.tensors[i]));
  }
  const fs::path dir = test::freshDir("model_format");
  writeModel(dir / "m.btfm", m);
  CHECK(readModel(dir / "m.btfm").take().tensors.size() == m.tensors.size());
}

TEST_CASE("every truncated prefix of a model is rejected with an input error") {
  const std::vector<std::byte> bytes = encodeModel(smallModel());
  for (size_t n = 0; n < bytes.size(); ++n) {
    const Result<Model> r = decodeModel(std::span(bytes).first(n));
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().kind == ErrorKind::Input);
  }
}

TEST_CASE("corrupt, wrong-version and hostile models give clear errors") {
  const std::vector<std::byte> good = encodeModel(smallModel());
  auto with = [&](size_t offset, uint32_t value) {
    std::vector<std::byte> b = good;
    std::memcpy(b.data() + offset, &value, 4);
    return decodeModel(b, "m.btfm");
  };
  CHECK(with(8, 2).error().describe() == "m.btfm: version: version 2 (this btfx reads 1)");
  CHECK(with(16, 0xFFFFFFFFu).error().field == "polygon count");
  CHECK(with(28, 0x7FFFFFFFu).error().field == "texel count");
  CHECK_FALSE(with(20, 1000000).ok()); // vertex count that the file cannot hold
  std::vector<std::byte> flipped = good;
  flipped[good.size() / 2] ^= std::byte{0x10};
  CHECK(decodeModel(flipped, "m.btfm").error().describe() == "m.btfm: checksum: mismatch (corrupt file)");
  std::vector<std::byte> longer = good;
  longer.push_back(std::byte{0});
  CHECK_FALSE(decodeModel(longer).ok());
}

TEST_CASE("factor arrays are 16-byte aligned in the payload") {
  const Model m = smallModel();
  const std::vector<std::byte> bytes = encodeModel(m);
  uint64_t payloadOffset = 0;
  std::memcpy(&payloadOffset, bytes.data() + 64, 8);
  CHECK(payloadOffset % 16 == 0);
}
