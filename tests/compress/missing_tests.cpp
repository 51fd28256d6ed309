#include <doctest/doctest.h>

#include <algorithm>

#include "compress/missing.h"
#include "compress/polygon_compressor.h"
#include "bench/synthetic_btf.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;

TEST_CASE("the first fill takes the same view's captured textures, then the same light's") {
  const Grid g{2, 2, 1, 2, 1}; // 2 texels, 2 views, 2 lights
  // Textures (view, light): (0,0) present 1,2; (0,1) missing; (1,0) missing; (1,1) missing.
  const std::vector<float> values = {1, 2, 0, 0, 0, 0, 0, 0};
  const std::vector<uint8_t> present = {1, 0, 0, 0};
  const std::vector<float> f = imputeMissing(g, values, present);
  CHECK(f == std::vector<float>{1, 2, 1, 2, 1, 2, 1, 2}); // view 0 from (0,0); (1,0) by light; (1,1) by all
  const std::vector<uint8_t> none = {0, 0, 0, 0};
  CHECK(imputeMissing(g, values, none) == std::vector<float>(8, 0.0f));
}

TEST_CASE("weighted missing entries meet the rule on the captured textures with fewer terms than zeros") {
  const SyntheticBtfOptions data = test::smallBtf();
  size_t dcTerms = 0, weightedTerms = 0;
  for (uint64_t i = 0; i < 3; ++i) {
    const PolygonTextures p = syntheticPolygon(data, i);
    REQUIRE(std::count(p.present.begin(), p.present.end(), uint8_t(0)) > 0);
    for (Method m : {Method::Tpe3, Method::Tpe4}) {
      ChannelOptions o = paperChannelOptions(m);
      const ChannelResult dc = compressChannel(p.grid, p.channel(0), o, "t", p.present);
      o.missing = MissingMode::Weighted;
      const ChannelResult w = compressChannel(p.grid, p.channel(0), o, "t", p.present);
      const size_t captured = size_t(std::count(p.present.begin(), p.present.end(), uint8_t(1)));
      CHECK(w.stats.targetSquared == doctest::Approx(15.0 * 15.0 * double(captured)));
      // The reported error is the captured textures' error of what the model decodes to.
      const double measured = presentResidualSquared(p.grid, p.channel(0), decodeChannel(p.grid, w), p.present);
      CHECK(w.stats.residualSquared == doctest::Approx(measured));
      CHECK(w.stats.metTarget);
      CHECK(measured <= w.stats.targetSquared);
      dcTerms += dc.terms.terms();
      weightedTerms += w.terms.terms();
    }
  }
  MESSAGE("terms over 6 tensors: zeros (paper) " << dcTerms << ", weighted " << weightedTerms);
  CHECK(weightedTerms < dcTerms);
}

TEST_CASE("without missing textures the weighted mode is the paper's") {
  SyntheticBtfOptions data = test::smallBtf();
  data.occludedDiagonal = false;
  PolygonTextures p = syntheticPolygon(data, 0);
  std::fill(p.present.begin(), p.present.end(), uint8_t(1));
  ChannelOptions o = paperChannelOptions(Method::Tpe3);
  const ChannelResult a = compressChannel(p.grid, p.channel(1), o, "t", p.present);
  o.missing = MissingMode::Weighted;
  const ChannelResult b = compressChannel(p.grid, p.channel(1), o, "t", p.present);
  CHECK(a.terms.q == b.terms.q);
}
