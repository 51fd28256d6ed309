#include <doctest/doctest.h>

#include <algorithm>
#include <optional>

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

TEST_CASE("the first fill is each missing texture's mean of its view's, else its light's, else all captured textures") {
  // A 6 x 3 lattice with view 2 and light 1 wholly missing, and a scattered quarter of the rest.
  const Grid g{5, 6, 1, 3, 1};
  const size_t textures = 18, texels = 5;
  std::vector<float> values(textures * texels);
  std::vector<uint8_t> present(textures);
  uint32_t s = 77;
  for (float& v : values) v = float((s = s * 1664525u + 1013904223u) >> 8) * 0x1.0p-24f * 100.0f;
  for (size_t t = 0; t < textures; ++t) present[t] = (t / 3 != 2 && t % 3 != 1 && (t * 7) % 4 != 0) ? 1 : 0;
  const std::vector<float> f = imputeMissing(g, values, present);
  const auto meanOf = [&](auto select, size_t i) {
    double sum = 0;
    size_t n = 0;
    for (size_t t = 0; t < textures; ++t)
      if (present[t] && select(t)) sum += values[t * texels + i], ++n;
    return n ? std::optional<double>(sum / double(n)) : std::nullopt;
  };
  size_t missing = 0;
  for (size_t t = 0; t < textures; ++t)
    for (size_t i = 0; i < texels; ++i) {
      CAPTURE(t);
      if (present[t]) {
        CHECK(f[t * texels + i] == values[t * texels + i]);
        continue;
      }
      missing += i == 0;
      std::optional<double> m = meanOf([&](size_t u) { return u / 3 == t / 3; }, i);
      if (!m) m = meanOf([&](size_t u) { return u % 3 == t % 3; }, i);
      if (!m) m = meanOf([](size_t) { return true; }, i);
      CHECK(f[t * texels + i] == float(*m));
    }
  CHECK(missing > 6);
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
