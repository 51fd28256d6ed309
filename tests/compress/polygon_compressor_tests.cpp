#include <doctest/doctest.h>

#include "compress/btf_database.h"
#include "compress/model_format.h"
#include "compress/polygon_compressor.h"
#include "test_data.h"

using namespace btfx;
using namespace btfx::compress;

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
    Model m = compressDatabase(db, o);
    for (ModelChannel& t : m.tensors) t.seconds = 0; // timing is the one thing allowed to differ
    encoded.push_back(encodeModel(m));
    for (const ModelChannel& t : m.tensors) CHECK(t.residualSquared <= t.targetSquared);
  }
  CHECK(encoded[0] == encoded[1]);
  CHECK(encoded[0] == encoded[2]);
}
