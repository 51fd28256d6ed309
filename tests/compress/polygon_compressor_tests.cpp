#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "format/btf_database.h"
#include "format/colour_terms.h"
#include "format/model_format.h"
#include "compress/polygon_compressor.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;

namespace {

// A raw database at `path` of `count` synthetic polygons of `data` on a fan mesh; the polygons it holds.
std::vector<PolygonTextures> writeDatabase(const std::filesystem::path& path, const SyntheticBtfOptions& data, size_t count,
                                           DatabaseInfo info) {
  info.grid = data.grid;
  info.channels = uint32_t(data.channels);
  info.mesh = test::fanMesh(count);
  std::vector<PolygonTextures> polygons;
  DatabaseWriter w(path, info);
  for (size_t i = 0; i < count; ++i) w.write(polygons.emplace_back(syntheticPolygon(data, i)));
  w.commit();
  return polygons;
}

} // namespace

TEST_CASE("compressing a database gives byte-identical models for any thread count") {
  const auto dir = test::freshDir("polygon_compressor");
  DatabaseInfo info;
  info.grid = test::smallBtf().grid;
  info.mesh = test::fanMesh(4);
  {
    DatabaseWriter w(dir / "db.btfdb", info);
    for (size_t i = 0; i < 4; ++i) w.write(syntheticPolygon(test::smallBtf(), i));
    w.commit();
  }
  std::vector<std::vector<std::byte>> encoded;
  for (size_t threads : {1u, 2u, 3u}) {
    DatabaseReader db = DatabaseReader::open(dir / "db.btfdb").take();
    CompressOptions o;
    o.threads = threads;
    CompressTimings timings;
    const Model m = compressDatabase(db, o, {}, &timings);
    CHECK(timings.polygonCpuSeconds.size() == 4); // timing goes to the report, not the model
    encoded.push_back(encodeModel(m));
    for (const ModelChannel& t : m.tensors) CHECK(t.residualSquared <= t.targetSquared);
  }
  CHECK(encoded[0] == encoded[1]);
  CHECK(encoded[0] == encoded[2]);
}

TEST_CASE("a database with alpha and missing textures gives a model with presence, alpha and elevations") {
  const auto dir = test::freshDir("polygon_compressor_alpha");
  SyntheticBtfOptions data = test::smallBtf();
  data.alphaFraction = 0.5;
  DatabaseInfo info;
  info.hasAlpha = true;
  info.lightElevationStartDeg = -30;
  const std::vector<PolygonTextures> polygons = writeDatabase(dir / "db.btfdb", data, 6, info);
  DatabaseReader db = DatabaseReader::open(dir / "db.btfdb").take();
  const Model m = compressDatabase(db, CompressOptions{});
  CHECK(m.lightElevationStartDeg == -30.0f);
  CHECK(m.viewElevationStartDeg == 0.0f);
  REQUIRE(m.hasAlpha());
  size_t translucent = 0;
  for (size_t p = 0; p < 6; ++p) {
    for (size_t t = 0; t < data.grid.textures(); ++t) CHECK(m.present(p, t) == bool(polygons[p].present[t]));
    const bool wantAlpha = !alphaSamples(polygons[p]).empty();
    REQUIRE((m.alphaChannel(p) != nullptr) == wantAlpha);
    if (!wantAlpha) continue;
    ++translucent;
    const ModelChannel& a = *m.alpha[p];
    CHECK(a.method == Method::Tpe3);
    CHECK(a.residualSquared <= a.targetSquared);
    // Error on the present textures' alpha, recomputed from the decoded channel (the rule bounds it).
    const std::vector<float> want = alphaSamples(polygons[p]);
    const std::vector<double> got = decodeModelChannel(m.grid, a);
    double rss = 0;
    for (size_t k = 0; k < want.size(); ++k) rss += (got[k] - want[k]) * (got[k] - want[k]);
    CHECK(rss <= a.targetSquared * 1.0001);
  }
  CHECK(translucent > 0);
  CHECK(translucent < 6);
}

TEST_CASE("a TPE tensor the term cap stops short of the rule switches to the method that meets it") {
  // Rank 2 as a texel x texture matrix, but the texture vectors are random over (view, light), so as a
  // texel x view x light tensor every component needs about min(12, 18) rank-1 terms: 3D TPE cannot
  // meet the rule in 8 terms, the SVD meets it in 3 (the constant, which it does not separate, and two).
  PolygonTextures p;
  p.grid = test::smallBtf().grid;
  p.channels = 1;
  const size_t T = p.grid.textures(), n = p.grid.texels;
  p.present.assign(T, 1);
  p.values.resize(T * n);
  uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) * 0x1.0p-53;
  };
  std::vector<double> b(T), d(T);
  for (size_t t = 0; t < T; ++t) {
    b[t] = uniform() - 0.5;
    d[t] = uniform() - 0.5;
  }
  for (size_t t = 0; t < T; ++t)
    for (size_t i = 0; i < n; ++i)
      p.values[t * n + i] = float(120 + 150 * b[t] * std::sin(0.3 * double(i)) + 150 * d[t] * std::cos(0.7 * double(i)));
  ChannelOptions o = paperChannelOptions(Method::Tpe3);
  o.rule.maxTerms = 8;

  o.switchAtTermCap = false;
  const ModelChannel capped = compressPolygon(p, o, "p")[0];
  CHECK(capped.method == Method::Tpe3);
  CHECK(capped.terms.terms() == 8);
  CHECK(capped.residualSquared > capped.targetSquared);

  o.switchAtTermCap = true;
  const ModelChannel switched = compressPolygon(p, o, "p")[0];
  CHECK(switched.method == Method::Svd);
  CHECK(switched.terms.terms() <= 8);
  CHECK(switched.residualSquared <= switched.targetSquared);
  // What the model records decodes to within the rule.
  const std::vector<double> got = decodeModelChannel(p.grid, switched);
  double rss = 0;
  for (size_t k = 0; k < got.size(); ++k) rss += (got[k] - p.values[k]) * (got[k] - p.values[k]);
  CHECK(rss <= switched.targetSquared * 1.0001);
}

TEST_CASE("colour as a mode meets the summed rule in fewer bytes where the colours vary together, and best takes it") {
  // The synthetic BTF's colours are one albedo pattern scaled per channel under a white highlight: the
  // three channels share their terms.
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 1);
  const std::vector<ModelChannel> colour = compressPolygon(p, paperChannelOptions(Method::Colour), "p");
  const std::vector<ModelChannel> tpe3 = compressPolygon(p, paperChannelOptions(Method::Tpe3), "p");
  REQUIRE(colour.size() == 3);
  size_t colourBytes = 0, tpe3Bytes = 0;
  double tpe3Target = 0;
  for (size_t c = 0; c < 3; ++c) {
    CHECK(colour[c].method == Method::Colour);
    colourBytes += storedBytes(colour[c]);
    tpe3Bytes += storedBytes(tpe3[c]);
    tpe3Target += tpe3[c].targetSquared;
  }
  MESSAGE("colour mode " << colourBytes << " B in " << colour[0].terms.terms() << " terms; tpe3 " << tpe3Bytes << " B in "
                         << tpe3[0].terms.terms() + tpe3[1].terms.terms() + tpe3[2].terms.terms() << " terms");
  CHECK(colour[0].targetSquared == doctest::Approx(tpe3Target));
  CHECK(colour[0].residualSquared <= colour[0].targetSquared);
  CHECK(colourBytes < 0.8 * double(tpe3Bytes));
  // Best compares the colour tensor with the per-channel choice by bytes at the rule.
  Model m;
  m.grid = p.grid;
  m.channels = 3;
  m.mesh = test::fanMesh(1);
  m.tensors = compressPolygonBest(p, paperChannelOptions(Method::Tpe3), "p");
  CHECK(m.tensors[0].method == Method::Colour);
  CHECK(decodeModelColour(m, 0).size() == 3);
}

TEST_CASE("colour as a mode: a grey database is refused, weighted missing textures fall back to tpe3, alpha is tpe3") {
  const auto dir = test::freshDir("polygon_compressor_colour");
  SyntheticBtfOptions data = test::smallBtf();
  data.alphaFraction = 0.5;
  DatabaseInfo info;
  info.hasAlpha = true;
  writeDatabase(dir / "db.btfdb", data, 4, info);
  CompressOptions o;
  o.channel = paperChannelOptions(Method::Colour);
  {
    DatabaseReader db = DatabaseReader::open(dir / "db.btfdb").take();
    const Model m = compressDatabase(db, o);
    size_t colourPolygons = 0, alphas = 0;
    for (size_t i = 0; i < m.polygonCount(); ++i) {
      colourPolygons += colourMode(m, i);
      if (const ModelChannel* a = m.alphaChannel(i)) alphas += a->method == Method::Tpe3;
    }
    CHECK(colourPolygons == 4);
    CHECK(alphas > 0);
    CHECK(decodeModel(encodeModel(m)).take().tensors[0].method == Method::Colour);
  }
  {
    o.channel.missing = MissingMode::Weighted;
    DatabaseReader db = DatabaseReader::open(dir / "db.btfdb").take();
    const Model m = compressDatabase(db, o);
    for (size_t i = 0; i < m.polygonCount(); ++i) {
      const PolygonTextures p = db.read(i).take();
      const bool missing = std::find(p.present.begin(), p.present.end(), uint8_t(0)) != p.present.end();
      CHECK(colourMode(m, i) == !missing);
    }
  }
  info.hasAlpha = false;
  data.alphaFraction = 0;
  data.channels = 1;
  writeDatabase(dir / "grey.btfdb", data, 4, info);
  DatabaseReader grey = DatabaseReader::open(dir / "grey.btfdb").take();
  o.channel.missing = MissingMode::Dc;
  CHECK_THROWS_WITH_AS(compressDatabase(grey, o), doctest::Contains("colour as a mode needs 3 colour channels"), Failure);
}
