#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "compress/channel_compressor.h"
#include "compress/polygon_compressor.h"
#include "format/colour_terms.h"
#include "bench/synthetic_btf.h"
#include "engine/render/gpu_model.h"
#include "engine/render/model_decode_pass.h"
#include "support/gpu_fixture.h"

using namespace btfx;

namespace {

// A small compressed model of synthetic polygons (texture, specular lobe, blank diagonal), all three
// channels by `method`, and the CPU decode of each channel tensor (from the stored 16-bit numbers).
struct SmallModel {
  format::Model model;
  std::vector<std::vector<double>> cpu; // [polygon * channels + c][texture * texels + texel]
};

SmallModel makeModel(format::Method method, bool separateDc) {
  bench::SyntheticBtfOptions o;
  o.grid = {21, 4, 2, 4, 3}; // side-6 texel triangle, 8 views, 12 lights
  o.channels = 3;
  SmallModel s;
  s.model.grid = o.grid;
  s.model.channels = 3;
  const uint32_t polygons = 3;
  for (uint32_t p = 0; p < polygons; ++p) {
    const format::PolygonTextures textures = bench::syntheticPolygon(o, p);
    if (method == format::Method::Colour) { // one tensor for the three channels: the engine shares its factors
      compress::ChannelOptions options = compress::paperChannelOptions(method);
      options.rule.rssPerTexture = 2.0;
      for (format::ModelChannel& c : compress::compressPolygon(textures, options, "test")) s.model.tensors.push_back(std::move(c));
      REQUIRE(format::colourMode(s.model, p));
      for (std::vector<double>& c : compress::decodeModelColour(s.model, p)) s.cpu.push_back(std::move(c));
    }
    for (uint32_t c = 0; c < 3 && method != format::Method::Colour; ++c) {
      compress::ChannelOptions options;
      options.method = method;
      options.separateDc = separateDc;
      options.rule.rssPerTexture = 2.0; // many terms: exercise the term loop
      const compress::ChannelResult r = compress::compressChannel(o.grid, textures.channel(c), options);
      format::ModelChannel mc;
      mc.method = r.method;
      mc.dc = r.dc;
      mc.terms = r.terms;
      mc.tucker = r.tucker;
      s.model.tensors.push_back(mc);
      s.cpu.push_back(compress::decodeChannel(o.grid, r));
    }
    s.model.mesh.positions.insert(s.model.mesh.positions.end(), {0, 0, 0, 1, 0, 0, 0, 1, 0});
    s.model.mesh.indices.insert(s.model.mesh.indices.end(), {3 * p, 3 * p + 1, 3 * p + 2});
  }
  return s;
}

} // namespace

TEST_CASE("the compute pass decodes a model's textures from its 16-bit numbers as the CPU does") {
  test::GpuFixture gpu;
  engine::ModelDecodePass pass(gpu.device());
  struct Case {
    format::Method method;
    bool dc;
  };
  for (Case c : {Case{format::Method::Tpe3, true}, Case{format::Method::Tpe4, true}, Case{format::Method::Svd, false},
                 Case{format::Method::Svd, true}, Case{format::Method::Tucker, true}, Case{format::Method::Colour, true}}) {
    CAPTURE(format::methodName(c.method));
    CAPTURE(c.dc);
    const SmallModel s = makeModel(c.method, c.dc);
    const bool tucker = c.method == format::Method::Tucker;
    REQUIRE((tucker ? s.model.tensors[0].tucker.ranks[0] : s.model.tensors[0].terms.terms()) > 2);
    const engine::GpuModel model(gpu.device(), s.model);
    const format::Grid& g = s.model.grid;

    // Every texture of polygon 1, and a few of the others, in scrambled slots.
    std::vector<gpu::DecodeRequest> requests;
    uint32_t slot = 0;
    for (uint32_t v = 0; v < g.views(); ++v)
      for (uint32_t l = 0; l < g.lights(); ++l) requests.push_back({1, v, l, slot++});
    requests.push_back({0, 3, 7, slot++});
    requests.push_back({2, 7, 11, slot++});
    std::reverse(requests.begin(), requests.end());
    const std::vector<float> decoded = pass.decode(model, requests);

    double worst = 0, largest = 0;
    for (const gpu::DecodeRequest& r : requests)
      for (uint32_t ch = 0; ch < 3; ++ch)
        for (uint32_t t = 0; t < g.texels; ++t) {
          const double cpu = s.cpu[r.polygon * 3 + ch][(r.view * g.lights() + r.light) * g.texels + t];
          const double got = decoded[(r.slot * 3 + ch) * g.texels + t];
          worst = std::max(worst, std::abs(cpu - got));
          largest = std::max(largest, std::abs(cpu));
        }
    MESSAGE(format::methodName(c.method) << ": largest |gpu - cpu| " << worst << " on values up to " << largest);
    CHECK(largest > 10.0);
    // float32 sums against double; 8-bit quantisation is 100 times coarser. Tucker is drawn in SVD form,
    // its per-texture coefficients re-quantised to 16 bits (engine/gpu_model.cpp): still 40 times finer.
    CHECK(worst < (tucker ? 1e-4 : 2e-5) * largest);
  }
}

TEST_CASE("decode requests outside the model are refused") {
  test::GpuFixture gpu;
  engine::ModelDecodePass pass(gpu.device());
  const SmallModel s = makeModel(format::Method::Tpe3, true);
  const engine::GpuModel model(gpu.device(), s.model);
  const gpu::DecodeRequest bad[] = {{3, 0, 0, 0}};
  CHECK_THROWS_AS(pass.decode(model, bad), Failure);
  const gpu::DecodeRequest badView[] = {{0, 8, 0, 0}};
  CHECK_THROWS_AS(pass.decode(model, badView), Failure);
}

TEST_CASE("a model past the 128 MiB one binding spans decodes right, its last polygon included") {
  // Three polygons of SVD tensors with 4096 terms each: 3 x 3 x 4096 x (136 + 2592) int16 = 201 MB of
  // factors, beyond lavapipe's maxStorageBufferRange; the factors are reached by device address.
  test::GpuFixture gpu;
  format::Model model;
  model.grid = {136, 12, 3, 12, 6};
  model.channels = 3;
  const size_t terms = 4096, texels = model.grid.texels, textures = model.grid.textures();
  uint32_t state = 12345;
  auto next = [&state] { return state = state * 1664525u + 1013904223u; };
  for (uint32_t p = 0; p < 3; ++p) {
    for (uint32_t c = 0; c < 3; ++c) {
      format::ModelChannel mc;
      mc.method = format::Method::Svd;
      format::QuantizedExpansion& e = mc.terms;
      e.dims = {texels, textures};
      e.alpha.assign(terms, 1.0f);
      e.scales.assign(2, std::vector<float>(terms, 1.0f));
      e.q.resize(2);
      for (size_t m = 0; m < 2; ++m) {
        e.q[m].resize(terms * e.dims[m]);
        for (int16_t& v : e.q[m]) v = int16_t(int(next() >> 17) - 16384);
      }
      model.tensors.push_back(std::move(mc));
    }
    model.mesh.positions.insert(model.mesh.positions.end(), {0, 0, 0, 1, 0, 0, 0, 1, 0});
    model.mesh.indices.insert(model.mesh.indices.end(), {3 * p, 3 * p + 1, 3 * p + 2});
  }
  engine::GpuModel gpuModel(gpu.device(), model);
  engine::ModelDecodePass pass(gpu.device());
  const gpu::DecodeRequest request{2, 35, 71, 0}; // the last polygon, view, light
  const std::vector<float> out = pass.decode(gpuModel, std::span(&request, 1));
  REQUIRE(out.size() == 3 * texels);
  double worst = 0, largest = 0;
  for (uint32_t c = 0; c < 3; ++c) {
    const format::QuantizedExpansion& e = model.tensors[2 * 3 + c].terms;
    const size_t texture = size_t(request.view) * model.grid.lights() + request.light;
    for (size_t t = 0; t < texels; t += 15) {
      double sum = 0;
      for (size_t k = 0; k < terms; ++k)
        sum += double(e.alpha[k]) * (e.q[0][k * texels + t] / 32767.0) * (e.q[1][k * textures + texture] / 32767.0);
      worst = std::max(worst, std::abs(sum - double(out[c * texels + t])));
      largest = std::max(largest, std::abs(sum));
    }
  }
  MESSAGE("largest |gpu - cpu| " << worst << " on values up to " << largest);
  CHECK(largest > 1.0); // sums of 4096 random terms: a wrong address would differ by about this
  CHECK(worst < 1e-3);
}
