#include <doctest/doctest.h>

#include "format/btf_database.h"
#include "format/model_format.h"
#include "compress/polygon_compressor.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;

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
  info.grid = data.grid;
  info.mesh = test::fanMesh(6);
  info.hasAlpha = true;
  info.lightElevationStartDeg = -30;
  std::vector<PolygonTextures> polygons;
  {
    DatabaseWriter w(dir / "db.btfdb", info);
    for (size_t i = 0; i < 6; ++i) w.write(polygons.emplace_back(syntheticPolygon(data, i)));
    w.commit();
  }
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
