#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "format/colour_terms.h"
#include "format/crc32.h"
#include "format/model_file.h"
#include "format/model_format.h"
#include "compress/colour_space.h"
#include "compress/polygon_compressor.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;
namespace fs = std::filesystem;

namespace {

// Three polygons (tpe3, svd, tucker), three channels, methods mixed per polygon (the format allows a per-polygon choice);
// presence from the data; alpha on polygon 0 only (the others are opaque).
Model smallModel() {
  SyntheticBtfOptions data = test::smallBtf();
  Model m;
  m.grid = data.grid;
  m.channels = 3;
  m.mesh = test::fanMesh(3);
  m.lightElevationStartDeg = -30;
  for (size_t i = 0; i < 3; ++i) {
    data.alphaFraction = i == 0 ? 1.0 : 0.0;
    PolygonTextures p = syntheticPolygon(data, i);
    if (i != 0) p.alpha.assign(p.grid.textures() * p.grid.texels, 1.0f);
    const Method methods[] = {Method::Tpe3, Method::Svd, Method::Tucker};
    const ChannelOptions options = paperChannelOptions(methods[i]);
    for (ModelChannel& c : compressPolygon(p, options, "p")) m.tensors.push_back(std::move(c));
    const std::vector<uint32_t> bits = presenceBits(p.present);
    m.presence.insert(m.presence.end(), bits.begin(), bits.end());
    m.alpha.push_back(compressAlpha(p, options, false, "p"));
  }
  return m;
}

// Rewrites a u32 at `offset` and fixes the checksums, as a hostile writer would.
std::vector<std::byte> withValidCrc(std::vector<std::byte> b, size_t offset, uint32_t value) {
  std::memcpy(b.data() + offset, &value, 4);
  resealModel(b);
  return b;
}

// The same bytes read as an older version: the version word, and the checksum-array offset (version 5) zeroed.
std::vector<std::byte> asVersion(std::vector<std::byte> b, uint32_t version) {
  std::memset(b.data() + 100, 0, 12);
  return withValidCrc(std::move(b), 8, version);
}

template <typename T>
T at(const std::vector<std::byte>& b, size_t offset) {
  T v;
  std::memcpy(&v, b.data() + offset, sizeof(T));
  return v;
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
    CHECK(back.tensors[i].tucker.core == m.tensors[i].tucker.core);
    CHECK(back.tensors[i].tucker.ranks == m.tensors[i].tucker.ranks);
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
  CHECK(with(8, 1).error().describe() ==
        "m.btfm: version: version 1 (this btfx reads 2 to 5; re-run `btfx compress`)");
  CHECK(with(8, 6).error().field == "version");
  CHECK(with(16, 0xFFFFFFFFu).error().field == "polygon count");
  CHECK(with(28, 0x7FFFFFFFu).error().field == "texel count");
  CHECK_FALSE(with(20, 1000000).ok()); // vertex count that the file cannot hold
  std::vector<std::byte> flipped = good;
  flipped[good.size() / 2] ^= std::byte{0x10};
  CHECK(decodeModel(flipped, "m.btfm").error().message.find("checksum") != std::string::npos);
  std::vector<std::byte> longer = good;
  longer.push_back(std::byte{0});
  CHECK_FALSE(decodeModel(longer).ok());
}

TEST_CASE("a model's bytes hold no timing: the same model encodes to the same bytes, version 5") {
  const std::vector<std::byte> a = encodeModel(smallModel()), b = encodeModel(smallModel());
  CHECK(a == b);
  CHECK(at<uint32_t>(a, 8) == 5);
}

TEST_CASE("the checked-in version-2 model (made by btfx at 0c02048..b51d769) still reads") {
  const fs::path v2 = fs::path(BTFX_SOURCE_DIR) / "tests" / "data" / "model_v2.btfm";
  const Model m = readModel(v2).take();
  CHECK(m.polygonCount() == 1);
  REQUIRE(m.tensors.size() == 3);
  CHECK(m.grid.texels == 136);
  CHECK(m.viewElevationStartDeg == 15.0f);
  for (const ModelChannel& t : m.tensors) {
    CHECK(t.method == Method::Tpe3);
    CHECK(t.terms.terms() == 4);
  }
  // Written again it is version 5 and decodes to the same samples.
  const std::vector<std::byte> v4 = encodeModel(m);
  CHECK(at<uint32_t>(v4, 8) == 5);
  const Model again = decodeModel(v4).take();
  for (size_t c = 0; c < 3; ++c) CHECK(decodeModelChannel(m.grid, m.tensors[c]) == decodeModelChannel(again.grid, again.tensors[c]));
}

TEST_CASE("non-triangle texel counts, reserved bytes and overlapping arrays are refused at read time") {
  const std::vector<std::byte> good = encodeModel(smallModel());
  const Result<Model> texels = decodeModel(withValidCrc(good, 28, 27), "m");
  CHECK(texels.error().field == "texel count");
  CHECK(texels.error().message.find("not a triangle number") != std::string::npos);
  CHECK(decodeModel(withValidCrc(good, 120, 1), "m").error().describe() == "m: header: reserved byte 120 is not zero");
  // View azimuth interval 61 degrees x 6 steps: past a turn.
  const Result<Model> turn = decodeModel(withValidCrc(good, 48, 0x42740000u), "m");
  CHECK(turn.error().field == "sampling interval");
  CHECK(turn.error().message.find("view azimuth interval 61") == 0);
  const size_t table = 128 + 12 * size_t(at<uint32_t>(good, 20)) + 12 * size_t(at<uint32_t>(good, 16));
  CHECK(decodeModel(withValidCrc(good, table + 44, 1), "m").error().describe() == "m: tensor 0: reserved word is not zero");
  // Tensor 1's factors moved onto tensor 0's: every size still fits, the checksum is right.
  const Result<Model> overlap = decodeModel(withValidCrc(good, table + 64 + 16, at<uint32_t>(good, table + 16)), "m");
  CHECK(overlap.error().field == "tensor 1");
  CHECK(overlap.error().message == "its arrays overlap another array in the payload");
}

TEST_CASE("factor arrays are 16-byte aligned in the payload") {
  const Model m = smallModel();
  const std::vector<std::byte> bytes = encodeModel(m);
  uint64_t payloadOffset = 0;
  std::memcpy(&payloadOffset, bytes.data() + 64, 8);
  CHECK(payloadOffset % 16 == 0);
}

TEST_CASE("elevation starts, presence and alpha round-trip; alpha decodes within its rule") {
  const Model m = smallModel();
  REQUIRE(m.alphaChannel(0) != nullptr);
  CHECK(m.alphaChannel(1) == nullptr);
  const Model back = decodeModel(encodeModel(m)).take();
  CHECK(back.viewElevationStartDeg == 0.0f);
  CHECK(back.lightElevationStartDeg == -30.0f);
  CHECK(back.presence == m.presence);
  const PolygonTextures p0 = syntheticPolygon(test::smallBtf(), 0);
  size_t missing = 0;
  for (size_t t = 0; t < m.grid.textures(); ++t) {
    CHECK(back.present(0, t) == bool(p0.present[t]));
    missing += p0.present[t] ? 0 : 1;
  }
  CHECK(missing > 0); // the data has missing textures, so the mask is exercised
  CHECK(back.presenceOf(1).size() == back.presenceWords());
  REQUIRE(back.hasAlpha());
  REQUIRE(back.alphaChannel(0) != nullptr);
  CHECK(back.alphaChannel(1) == nullptr);
  // The alpha channel decodes by the colour path, in [0, 1] units, within its (8-bit) rule.
  SyntheticBtfOptions data = test::smallBtf();
  data.alphaFraction = 1;
  const std::vector<float> want = alphaSamples(syntheticPolygon(data, 0));
  const ModelChannel& alpha0 = *back.alpha[0];
  const std::vector<double> got = decodeModelChannel(back.grid, alpha0);
  REQUIRE(got.size() == want.size());
  double rss = 0;
  for (size_t k = 0; k < got.size(); ++k) rss += (got[k] - want[k]) * (got[k] - want[k]);
  CHECK(rss <= alpha0.targetSquared * 1.0001);
  CHECK(std::sqrt(alpha0.targetSquared) == doctest::Approx(15.0 / 255 * std::sqrt(double(m.grid.textures()))));
  // A model without presence or alpha (older callers) writes every texture present and no alpha.
  Model plain = m;
  plain.presence.clear();
  plain.alpha.clear();
  const Model plainBack = decodeModel(encodeModel(plain)).take();
  CHECK_FALSE(plainBack.hasAlpha());
  for (size_t t = 0; t < m.grid.textures(); ++t) CHECK(plainBack.present(1, t));
}

TEST_CASE("hostile presence, alpha and elevation fields are refused even with a valid checksum") {
  const Model m = smallModel();
  const std::vector<std::byte> good = encodeModel(m);
  const uint64_t payload = at<uint64_t>(good, 64), presence = at<uint64_t>(good, 88);
  const uint32_t words = at<uint32_t>(good, 96);
  CHECK(words == m.presenceWords());
  CHECK(decodeModel(withValidCrc(good, 96, words + 1), "m").error().field == "presence words");
  CHECK(decodeModel(withValidCrc(good, 80, 0x7FC00000u), "m").error().field == "view elevation start"); // NaN
  CHECK(decodeModel(withValidCrc(good, 84, 0x42C80000u), "m").error().field == "light elevation start"); // 100
  CHECK(decodeModel(withValidCrc(good, 12, 6), "m").error().field == "flags");
  // A bit beyond the last texture (216 textures: bits 24..31 of word 6 are unused).
  const size_t lastWord = payload + presence + 4 * (words - 1);
  CHECK(decodeModel(withValidCrc(good, lastWord, at<uint32_t>(good, lastWord) | 0x80000000u), "m").error().field ==
        "presence");
  CHECK(decodeModel(withValidCrc(good, 88, 0x7FFFFFF0u), "m").error().field == "presence");
  // Polygon 1's alpha entry (the last of the table) is opaque: giving it terms is refused.
  const size_t meshBytes = 12 * m.mesh.vertexCount() + 12 * m.mesh.triangleCount();
  const size_t alpha1 = 128 + meshBytes + 64 * (m.tensors.size() + 1);
  CHECK(at<uint32_t>(good, alpha1 + 8) == 2u);
  CHECK(decodeModel(withValidCrc(good, alpha1 + 4, 3), "m").error().field == "alpha entry 1");
  // Polygon 0's alpha entry with an offset outside the payload.
  const size_t alpha0 = alpha1 - 64;
  CHECK(decodeModel(withValidCrc(good, alpha0 + 16, 0xFFFFFF00u), "m").error().field == "alpha entry 0");
}

TEST_CASE("a tucker entry decodes within its rule, and hostile ranks are refused") {
  const Model m = smallModel();
  const std::vector<std::byte> good = encodeModel(m);
  const Model back = decodeModel(good).take();
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 2);
  for (size_t c = 0; c < 3; ++c) {
    const ModelChannel& t = back.tensors[2 * 3 + c];
    REQUIRE(t.method == Method::Tucker);
    CHECK(t.tucker.ranks[0] < m.grid.texels); // a real truncation
    const std::vector<double> got = decodeModelChannel(back.grid, t);
    double rss = 0;
    for (size_t k = 0; k < got.size(); ++k) rss += (got[k] - p.channel(c)[k]) * (got[k] - p.channel(c)[k]);
    CHECK(rss == doctest::Approx(t.residualSquared).epsilon(1e-6));
    CHECK(rss <= t.targetSquared);
  }
  // The rank header of polygon 2's first tensor: r0 no longer equal to the entry's K, then a rank over its mode.
  const size_t meshBytes = 12 * m.mesh.vertexCount() + 12 * m.mesh.triangleCount();
  const size_t entry = 128 + meshBytes + 64 * 6;
  const size_t ranks = at<uint64_t>(good, 64) + at<uint64_t>(good, entry + 24);
  const uint32_t r0 = at<uint32_t>(good, ranks);
  CHECK(r0 == at<uint32_t>(good, entry + 4));
  CHECK(decodeModel(withValidCrc(good, ranks, r0 + 1), "m").error().field == "tensor 6");
  CHECK(decodeModel(withValidCrc(good, ranks + 4, 1000), "m").error().message == "tucker ranks out of range");
  CHECK(decodeModel(withValidCrc(good, ranks + 12, 1), "m").error().field == "tensor 6");
}

TEST_CASE("a lum/chroma model keeps its flag, decodes back to RGB within the summed rule, and needs 3 channels") {
  const SyntheticBtfOptions data = test::smallBtf();
  const PolygonTextures rgb = syntheticPolygon(data, 0);
  PolygonTextures ycc = rgb;
  rgbToLumChroma(ycc.values, ycc.grid.textures() * ycc.grid.texels);
  Model m;
  m.grid = data.grid;
  m.channels = 3;
  m.colourSpace = ColourSpace::LumChroma;
  m.mesh = test::fanMesh(1);
  m.tensors = compressPolygon(ycc, paperChannelOptions(Method::Tpe3), "p");
  const std::vector<std::byte> bytes = encodeModel(m);
  CHECK((at<uint32_t>(bytes, 12) & 2u) == 2u);
  const Model back = decodeModel(bytes).take();
  CHECK(back.colourSpace == ColourSpace::LumChroma);
  const std::vector<std::vector<double>> decoded = decodeModelColour(back, 0);
  const size_t n = m.grid.textures() * m.grid.texels;
  double residual = 0, data2 = 0;
  for (size_t c = 0; c < 3; ++c)
    for (size_t k = 0; k < n; ++k) {
      const double e = decoded[c][k] - double(rgb.values[c * n + k]);
      residual += e * e;
      data2 += double(rgb.values[c * n + k]) * double(rgb.values[c * n + k]);
    }
  // The turn is orthonormal: the RGB error is the three channels' errors, each within 15^2 per texture.
  const double bound = 3 * 15.0 * 15.0 * double(m.grid.textures());
  MESSAGE("lum/chroma RGB residual " << residual << " of bound " << bound << ", |R|/|A| " << std::sqrt(residual / data2));
  CHECK(residual <= bound);
  CHECK(residual > 0.1 * bound); // a real expansion, not a lossless one
  // RGB models read back as RGB; the flag on a model of another channel count is refused.
  CHECK(decodeModel(encodeModel(smallModel())).take().colourSpace == ColourSpace::Rgb);
  CHECK(decodeModel(withValidCrc(bytes, 24, 1), "m").error().field == "flags");
  Model grey = m;
  grey.channels = 1;
  grey.tensors.resize(1);
  CHECK_THROWS_AS(encodeModel(grey), Failure);
}

TEST_CASE("a factored DC round-trips to the same samples, and hostile DC fields are refused") {
  const PolygonTextures p = test::smoothDcPolygon();
  Model m;
  m.grid = p.grid;
  m.channels = 3;
  m.mesh = test::fanMesh(1);
  ChannelOptions options = paperChannelOptions(Method::Tpe3);
  options.factorDc = true;
  m.tensors = compressPolygon(p, options, "p");
  REQUIRE(m.tensors[0].dc.factored());
  const std::vector<std::byte> good = encodeModel(m);
  const Model back = decodeModel(good).take();
  for (size_t c = 0; c < 3; ++c) {
    CHECK(back.tensors[c].dc.factored() == m.tensors[c].dc.factored());
    CHECK(back.tensors[c].dc.factors.q == m.tensors[c].dc.factors.q);
    CHECK(back.tensors[c].dc.q == m.tensors[c].dc.q);
    CHECK(decodeModelChannel(back.grid, back.tensors[c]) == decodeModelChannel(m.grid, m.tensors[c]));
  }
  // Tensor 0's entry: flags at +8, DC scale at +40, DC terms (the reserved word) at +44.
  const size_t entry = 128 + 12 * size_t(at<uint32_t>(good, 20)) + 12 * size_t(at<uint32_t>(good, 16));
  const uint32_t terms = at<uint32_t>(good, entry + 44);
  CHECK(terms == m.tensors[0].dc.factors.terms());
  CHECK(decodeModel(withValidCrc(good, entry + 44, 0), "m").error().describe() == "m: tensor 0: factored DC terms out of range");
  CHECK(decodeModel(withValidCrc(good, entry + 44, 1000), "m").error().message == "factored DC terms out of range");
  CHECK(decodeModel(withValidCrc(good, entry + 8, 4), "m").error().message == "factored DC terms out of range");
  CHECK(decodeModel(withValidCrc(good, entry + 40, 0x3F800000u), "m").error().message == "a factored DC's scale is not zero");
  // Read as version 3, the DC terms are a reserved word that must be zero.
  CHECK(decodeModel(asVersion(good, 3), "m").error().message == "reserved word is not zero");
}

TEST_CASE("factor codes of 12, 10 and 8 bits round-trip packed, and a tucker entry's depth is refused") {
  Model m = smallModel();
  // Polygon 0 (tpe3) at 12, 10 and 8 bits per channel, polygon 1 (svd) at 8: re-quantised from the 16-bit codes.
  const uint32_t depths[6] = {12, 10, 8, 8, 8, 8};
  for (size_t i = 0; i < 6; ++i) {
    QuantizedExpansion& q = m.tensors[i].terms;
    const Expansion e = dequantize(q);
    q = quantize(e, depths[i]);
  }
  const std::vector<std::byte> good = encodeModel(m);
  CHECK(good.size() < encodeModel(smallModel()).size());
  const Model back = decodeModel(good).take();
  for (size_t i = 0; i < m.tensors.size(); ++i) {
    CHECK(back.tensors[i].terms.bits == m.tensors[i].terms.bits);
    CHECK(back.tensors[i].terms.q == m.tensors[i].terms.q);
    CHECK(back.tensors[i].terms.scales == m.tensors[i].terms.scales);
    CHECK(decodeModelChannel(back.grid, back.tensors[i]) == decodeModelChannel(m.grid, m.tensors[i]));
  }
  for (size_t n = 0; n < good.size(); n += 7) CHECK_FALSE(decodeModel(std::span(good).first(n)).ok());
  // Polygon 2's first entry is tucker: a depth there is refused; a depth in a version-3 file is an unknown flag.
  const size_t table = 128 + 12 * size_t(at<uint32_t>(good, 20)) + 12 * size_t(at<uint32_t>(good, 16));
  const size_t tucker = table + 64 * 6;
  REQUIRE(at<uint32_t>(good, tucker) == uint32_t(Method::Tucker));
  CHECK(decodeModel(withValidCrc(good, tucker + 8, at<uint32_t>(good, tucker + 8) | (3u << 3)), "m").error().message ==
        "a tucker entry's factors are 16-bit");
  CHECK(decodeModel(asVersion(good, 3), "m").error().message == "unknown flags");
}

TEST_CASE("zstd-coded factor blocks round-trip losslessly and smaller, and hostile coded blocks are refused") {
  Model m = smallModel();
  const std::vector<std::byte> plain = encodeModel(m);
  m.entropyCoded = true;
  const std::vector<std::byte> good = encodeModel(m);
  MESSAGE("plain " << plain.size() << " bytes, coded " << good.size());
  CHECK(good.size() < plain.size());
  const Model back = decodeModel(good).take();
  CHECK(back.entropyCoded);
  CHECK_FALSE(decodeModel(plain).take().entropyCoded);
  for (size_t i = 0; i < m.tensors.size(); ++i) {
    CHECK(back.tensors[i].terms.q == m.tensors[i].terms.q);
    CHECK(back.tensors[i].tucker.core == m.tensors[i].tucker.core);
    CHECK(decodeModelChannel(back.grid, back.tensors[i]) == decodeModelChannel(m.grid, m.tensors[i]));
  }
  CHECK(encodeModel(back) == good); // the same bytes again
  for (size_t n = 0; n < good.size(); n += 5) CHECK_FALSE(decodeModel(std::span(good).first(n)).ok());
  // Tensor 0's coded block: its size word past the payload, then one byte of its frame changed.
  const size_t table = 128 + 12 * size_t(at<uint32_t>(good, 20)) + 12 * size_t(at<uint32_t>(good, 16));
  const size_t block = at<uint64_t>(good, 64) + at<uint64_t>(good, table + 16);
  // What `--method best` counts for a coded model is what the file holds.
  CHECK(factorBlockBytes(m.tensors[0], true) == 4 + size_t(at<uint32_t>(good, block)));
  CHECK(decodeModel(withValidCrc(good, block, 0x7FFFFFFFu), "m").error().message == "array outside the payload");
  std::vector<std::byte> changed = good;
  changed[block + 4 + at<uint32_t>(good, block) / 2] ^= std::byte{0x5A};
  const Result<Model> bad = decodeModel(withValidCrc(changed, good.size() - 8, at<uint32_t>(changed, good.size() - 8)), "m");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().field == "tensor 0");
}

TEST_CASE("a colour-mode model round-trips, decodes within the summed rule, and hostile colour entries are refused") {
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 0);
  ChannelOptions options = paperChannelOptions(Method::Colour);
  options.factorDc = true;
  options.fewerBits = true;
  Model m;
  m.grid = p.grid;
  m.channels = 3;
  m.mesh = test::fanMesh(1);
  m.tensors = compressPolygon(p, options, "p");
  m.entropyCoded = true;
  REQUIRE(colourMode(m, 0));
  CHECK(m.tensors[0].terms.terms() > 0);
  CHECK(m.tensors[0].terms.dims == std::vector<size_t>{m.grid.texels, m.grid.views(), m.grid.lights(), 3});
  CHECK(m.tensors[1].terms.terms() == 0);
  CHECK(m.tensors[2].terms.terms() == 0);
  const Model back = decodeModel(encodeModel(m)).take();
  REQUIRE(colourMode(back, 0));
  CHECK(back.entropyCoded);
  CHECK(back.tensors[0].terms.q == m.tensors[0].terms.q);
  CHECK(back.tensors[0].terms.bits == m.tensors[0].terms.bits);
  const std::vector<std::vector<double>> decoded = decodeModelColour(back, 0);
  CHECK(decoded == decodeModelColour(m, 0));
  const size_t n = m.grid.textures() * m.grid.texels;
  double residual = 0;
  for (size_t c = 0; c < 3; ++c)
    for (size_t k = 0; k < n; ++k) residual += (decoded[c][k] - double(p.values[c * n + k])) * (decoded[c][k] - double(p.values[c * n + k]));
  // The rule summed over the three channels: 15^2 per texture each.
  CHECK(m.tensors[0].targetSquared == doctest::Approx(3 * 15.0 * 15.0 * double(m.grid.textures())));
  CHECK(residual == doctest::Approx(m.tensors[0].residualSquared).epsilon(1e-6));
  CHECK(residual <= m.tensors[0].targetSquared);
  CHECK(residual > 0.1 * m.tensors[0].targetSquared); // a real expansion
  CHECK_THROWS_AS(decodeModelChannel(m.grid, m.tensors[0]), Failure); // a colour channel decodes with its polygon

  // Polygon 0's channel 0 entry turned tpe3 (in an uncoded model, whose factor block a tpe3 entry reads
  // in part): two of its three entries are colour-mode.
  Model plain = m;
  plain.entropyCoded = false;
  const std::vector<std::byte> good = encodeModel(plain);
  const size_t entry = 128 + 12 * size_t(at<uint32_t>(good, 20)) + 12 * size_t(at<uint32_t>(good, 16));
  CHECK(at<uint32_t>(good, entry) == 4u);
  CHECK(decodeModel(withValidCrc(good, entry, 1), "m").error().describe() ==
        "m: tensor 0: a colour-mode polygon needs all of its 3 colour entries colour-mode (2 of 3 are)");
  CHECK(decodeModel(withValidCrc(good, entry + 64, 5), "m").error().message == "unknown method 5");
  // In memory: terms in another channel's entry, or a colour-mode entry in a grey model, are refused.
  Model shared = m;
  shared.tensors[1].terms = m.tensors[0].terms;
  CHECK_THROWS_AS(encodeModel(shared), Failure);
  Model grey = m;
  grey.channels = 1;
  grey.tensors.resize(1);
  CHECK_THROWS_AS(encodeModel(grey), Failure);
}

TEST_CASE("a version 5 model opens by its index and checks each polygon when it is first read") {
  const Model m = smallModel();
  const std::vector<std::byte> good = encodeModel(m);
  const fs::path path = test::freshDir("model_file") / "m.btfm";
  writeModel(path, m);
  const std::unique_ptr<ModelFile> file = ModelFile::open(path).take();
  CHECK(file->version() == 5);
  CHECK(file->bytesRead() < good.size()); // the index only
  for (size_t p = 0; p < 3; ++p) {
    const PolygonTensors t = file->polygon(p).take();
    REQUIRE(t.colour.size() == 3);
    for (size_t c = 0; c < 3; ++c) CHECK(decodeModelChannel(m.grid, t.colour[c]) == decodeModelChannel(m.grid, m.tensors[p * 3 + c]));
    CHECK(t.alpha.has_value() == (m.alpha[p].has_value()));
  }
  CHECK(file->bytesRead() <= good.size());
  // One byte of polygon 1's first factor block changed: the index still opens, polygons 0 and 2 still read,
  // polygon 1 is refused by name, and so is the whole model.
  const size_t table = 128 + 12 * size_t(at<uint32_t>(good, 20)) + 12 * size_t(at<uint32_t>(good, 16));
  std::vector<std::byte> bad = good;
  bad[at<uint64_t>(good, 64) + at<uint64_t>(good, table + 3 * 64 + 16) + 2] ^= std::byte{0x01};
  const std::unique_ptr<ModelFile> opened = ModelFile::view(bad, "m").take();
  CHECK(opened->polygon(0).ok());
  CHECK(opened->polygon(2).ok());
  CHECK(opened->polygon(1).error().describe() == "m: polygon 1: checksum mismatch (corrupt file)");
  CHECK(decodeModel(bad, "m").error().describe() == "m: polygon 1: checksum mismatch (corrupt file)");
  // A byte of the mesh changed: the index's checksum refuses it on open.
  std::vector<std::byte> mesh = good;
  mesh[130] ^= std::byte{0x01};
  CHECK(ModelFile::view(mesh, "m").error().field == "checksum");
}
