#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "bench/render_bench.h"
#include "bench/synthetic_btf.h"
#include "compress/polygon_compressor.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"

using namespace btfx;

namespace {

format::Model smallModel(size_t polygons) {
  const bench::SyntheticBtfOptions data = test::smallBtf();
  format::Model model;
  model.grid = data.grid;
  model.channels = uint32_t(data.channels);
  model.mesh = test::fanMesh(polygons);
  for (size_t p = 0; p < polygons; ++p)
    for (format::ModelChannel& c : compress::compressPolygon(bench::syntheticPolygon(data, p),
                                                             compress::paperChannelOptions(format::Method::Tpe3), "test"))
      model.tensors.push_back(std::move(c));
  return model;
}

} // namespace

TEST_CASE("bench render: a model cut to K terms keeps at most K per tensor") {
  const format::Model model = smallModel(1);
  const format::Model cut = bench::truncatedModel(model, 1);
  REQUIRE(cut.tensors.size() == model.tensors.size());
  for (size_t i = 0; i < cut.tensors.size(); ++i) {
    CHECK(cut.tensors[i].terms.terms() == std::min<size_t>(1, model.tensors[i].terms.terms()));
    for (size_t mode = 0; mode < cut.tensors[i].terms.q.size(); ++mode)
      CHECK(cut.tensors[i].terms.q[mode].size() == cut.tensors[i].terms.terms() * cut.tensors[i].terms.dims[mode]);
  }
}

TEST_CASE("bench render: one row per term count, path and camera, in order, each reported as it is measured") {
  test::GpuFixture gpu;
  const format::Model model = smallModel(2);
  bench::RenderBenchOptions options;
  options.width = 48;
  options.height = 32;
  options.frames = 2;
  options.warmup = 0;
  options.terms = {1};
  options.azimuth = 195; // the fan faces -z
  size_t seen = 0;
  const bench::RenderBenchResult result =
      bench::runRenderBench(gpu.device(), model, options, [&](const bench::RenderBenchRow&) { ++seen; });
  REQUIRE(result.rows.size() == 8);
  CHECK(seen == 8);
  CHECK(result.deviceName == gpu.device().name());
  const char* paths[] = {"decode", "decode", "factored", "factored"};
  for (size_t i = 0; i < 8; ++i) {
    const bench::RenderBenchRow& r = result.rows[i];
    CHECK(r.path == paths[i % 4]);
    CHECK(r.camera == (i % 2 == 0 ? "still" : "moving"));
    CHECK(r.medianMs > 0);
    CHECK(r.texturesUsed > 0);
    CHECK(r.coldMs > 0);
    // lavapipe has timestamps: the draw takes time on the GPU, the decode no less than nothing.
    CHECK(r.drawGpuMs > 0);
    CHECK(r.decodeGpuMs >= 0);
    if (r.path == "decode" && r.camera == "still") CHECK(r.coldDecoded == r.texturesUsed); // what its cold frame decoded
    if (i >= 4) CHECK(r.terms == 1);
  }
  CHECK(bench::formatRenderBenchRow(result.rows[0]).find("decode   still  K ") == 0);
  CHECK(bench::formatRenderBenchSummary("m.btfm", model, options, result)
            .find("model m.btfm: 2 polygons, 3 channels, 28 texels x 216 textures; 48x32 frames on ") == 0);
  const std::string csv = bench::formatRenderBenchCsv(result.rows);
  CHECK(csv.find("path,camera,mean_terms,") == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 9);

  options.paths = {"factored"};
  options.terms = {};
  CHECK(bench::runRenderBench(gpu.device(), model, options).rows.size() == 2);
}
