#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "compress/channel_compressor.h"
#include "compress/polygon_compressor.h"
#include "bench/synthetic_btf.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;

namespace {

std::vector<float> constantSet(const Grid& g, float value) { return std::vector<float>(g.textures() * g.texels, value); }

double rss(const Grid& g, std::span<const float> values, const ChannelResult& r) {
  const std::vector<double> decoded = decodeChannel(g, r);
  double s = 0;
  for (size_t i = 0; i < decoded.size(); ++i) s += (decoded[i] - values[i]) * (decoded[i] - values[i]);
  return s;
}

} // namespace

TEST_CASE("an all-zero texture set needs no terms and decodes to zero") {
  const Grid g{28, 6, 2, 6, 3};
  const std::vector<float> zeros = constantSet(g, 0.0f);
  for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4}) {
    const ChannelResult r = compressChannel(g, zeros, paperChannelOptions(m));
    CHECK(r.terms.terms() == 0);
    CHECK(r.stats.metTarget);
    for (double v : decodeChannel(g, r)) CHECK(v == 0.0);
  }
}

TEST_CASE("a constant texture set is all DC") {
  const Grid g{28, 6, 2, 6, 3};
  const std::vector<float> values = constantSet(g, 117.0f);
  ChannelOptions o = paperChannelOptions(Method::Tpe3);
  o.rule = StoppingRule{.eps = 1e-12};
  const ChannelResult r = compressChannel(g, values, o);
  CHECK(r.terms.terms() == 0);
  for (double v : decodeChannel(g, r)) CHECK(v == doctest::Approx(117.0).epsilon(1e-4));
}

TEST_CASE("NaN or infinite samples are a clear input error") {
  const Grid g{28, 6, 2, 6, 3};
  for (float bad : {std::nanf(""), INFINITY}) {
    std::vector<float> values = constantSet(g, 1.0f);
    values[77] = bad;
    try {
      compressChannel(g, values, paperChannelOptions(Method::Tpe3), "db.btf polygon 3");
      FAIL("no error");
    } catch (const Failure& f) {
      CHECK(f.error().kind == ErrorKind::Input);
      CHECK(f.error().describe() == std::string("db.btf polygon 3: sample 77: ") +
                                        (std::isnan(bad) ? "is NaN" : "is infinite"));
    }
  }
}

TEST_CASE("every method meets the per-texture RSS rule after 16-bit quantisation, blank diagonal included") {
  const SyntheticBtfOptions data = test::smallBtf();
  const PolygonTextures p = syntheticPolygon(data, 3);
  size_t missing = 0;
  for (uint8_t present : p.present) missing += present ? 0 : 1;
  CHECK(missing >= data.grid.views() / 2); // the occluded diagonal at least
  for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4}) {
    CAPTURE(methodName(m));
    const ChannelResult r = compressChannel(p.grid, p.channel(1), paperChannelOptions(m));
    CHECK(r.stats.metTarget);
    CHECK(r.stats.targetSquared == doctest::Approx(225.0 * double(p.grid.textures())));
    // Measured from a full decode, independently of the compressor's own check.
    CHECK(rss(p.grid, p.channel(1), r) == doctest::Approx(r.stats.residualSquared).epsilon(1e-6));
    CHECK(rss(p.grid, p.channel(1), r) <= r.stats.targetSquared);
    CHECK(r.terms.terms() > 0);
  }
}

TEST_CASE("the eps rule and the term cap stop the expansion") {
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 5);
  ChannelOptions o = paperChannelOptions(Method::Tpe3);
  o.rule = StoppingRule{.eps = 1e-3};
  const ChannelResult loose = compressChannel(p.grid, p.channel(0), o);
  CHECK(loose.stats.residualSquared < 1e-3 * loose.stats.dataSquared);
  o.rule = StoppingRule{.eps = 1e-6};
  const ChannelResult tight = compressChannel(p.grid, p.channel(0), o);
  CHECK(tight.terms.terms() > loose.terms.terms());
  o.rule.maxTerms = 2;
  const ChannelResult capped = compressChannel(p.grid, p.channel(0), o);
  CHECK(capped.terms.terms() == 2);
  CHECK_FALSE(capped.stats.metTarget);
}

TEST_CASE("expanding in the projected core meets the same rule with about the same terms as the full tensor") {
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 8);
  ChannelOptions o = paperChannelOptions(Method::Tpe3);
  const ChannelResult projected = compressChannel(p.grid, p.channel(2), o);
  o.project = false;
  const ChannelResult plain = compressChannel(p.grid, p.channel(2), o);
  CHECK(projected.stats.metTarget);
  CHECK(plain.stats.metTarget);
  MESSAGE("terms: projected " << projected.terms.terms() << ", plain " << plain.terms.terms());
  CHECK(double(projected.terms.terms()) <= 1.25 * double(plain.terms.terms()) + 2);
}

TEST_CASE("1-texel, 1-view and 1-light texture sets compress without NaN") {
  for (Grid g : {Grid{1, 6, 2, 6, 3}, Grid{28, 1, 1, 6, 3}, Grid{28, 6, 2, 1, 1}}) {
    SyntheticBtfOptions data = test::smallBtf();
    data.grid = g;
    data.occludedDiagonal = false;
    const PolygonTextures p = syntheticPolygon(data, 1);
    for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4}) {
      ChannelOptions o = paperChannelOptions(m);
      o.rule = StoppingRule{.eps = 1e-8};
      const ChannelResult r = compressChannel(g, p.channel(0), o);
      CHECK(std::isfinite(r.stats.residualSquared));
      CHECK(r.stats.metTarget);
    }
  }
}

TEST_CASE("colour as one more mode meets the rule summed over the channels") {
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 2);
  const Grid& g = p.grid;
  Tensor a({g.texels, g.views(), g.lights(), p.channels});
  for (size_t c = 0; c < p.channels; ++c)
    for (size_t t = 0; t < g.textures(); ++t)
      for (size_t x = 0; x < g.texels; ++x)
        a.data[(x * g.textures() + t) * p.channels + c] = double(p.values[(c * g.textures() + t) * g.texels + x]);
  const ChannelResult r = compressPacked(a, g.textures() * p.channels, paperChannelOptions(Method::Tpe3));
  CHECK(r.stats.metTarget);
  CHECK(r.stats.targetSquared == doctest::Approx(225.0 * double(g.textures() * p.channels)));
  CHECK(r.dc.q.size() == g.textures() * p.channels); // DC per texture and colour
  CHECK(r.terms.dims == std::vector<size_t>{g.texels, g.views(), g.lights(), p.channels});
}

TEST_CASE("codes of 8, 10 and 12 bits are multiples of their step, and the largest decodes to the vector's maximum") {
  const std::vector<double> x = {0.5, -1.25, 0.001, 1.0, -0.75};
  for (uint32_t bits : {8u, 10u, 12u, 16u}) {
    const float scale = vectorScale(x.data(), x.size(), bits);
    const int step = 1 << (16 - bits);
    double worst = 0;
    for (double v : x) {
      const int16_t q = quantizeValue(v, scale, bits);
      CHECK(q % step == 0);
      const double back = double(scale) * double(q) / kQuantMax;
      worst = std::max(worst, std::abs(back - v));
    }
    const double largest = double(scale) * double(quantizeValue(-1.25, scale, bits)) / kQuantMax;
    CHECK(largest == doctest::Approx(-1.25).epsilon(1e-6));
    CHECK(worst <= 1.25 / double((1 << (bits - 1)) - 1) * 0.5 * (1 + 1e-6));
  }
}

TEST_CASE("fewer bits meet the rule on the residual and never take more bytes than 16") {
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 2);
  for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4}) {
    ChannelOptions sixteen = paperChannelOptions(m);
    ChannelOptions fewer = sixteen;
    fewer.fewerBits = true;
    for (size_t c = 0; c < 3; ++c) {
      const ChannelResult a = compressChannel(p.grid, p.channel(c), sixteen);
      const ChannelResult b = compressChannel(p.grid, p.channel(c), fewer);
      CHECK(b.stats.metTarget);
      CHECK(b.terms.terms() == a.terms.terms());
      CHECK(expansionBytes(b.terms) <= expansionBytes(a.terms));
      const std::vector<double> got = decodeChannel(p.grid, b);
      double rss = 0;
      for (size_t k = 0; k < got.size(); ++k) rss += (got[k] - p.channel(c)[k]) * (got[k] - p.channel(c)[k]);
      CHECK(rss == doctest::Approx(b.stats.residualSquared).epsilon(1e-6));
      CHECK(rss <= b.stats.targetSquared);
      if (c == 0) MESSAGE(methodName(m) << ": " << b.terms.bits << " bits, " << expansionBytes(a.terms) << " -> " << expansionBytes(b.terms) << " bytes");
    }
  }
}

TEST_CASE("HDR samples of 1e-30 and 1e30 compress like their 8-bit shape, with the same terms") {
  // Float Grams would square these out of float's range (1e-60 underflows, 1e60 overflows): the
  // projection must scale them, and the result must be the 8-bit set's scaled.
  const PolygonTextures p = syntheticPolygon(test::smallBtf(), 8);
  const std::span<const float> channel = p.channel(1);
  const std::vector<float> base(channel.begin(), channel.end());
  ChannelOptions o = paperChannelOptions(Method::Tpe3);
  o.rule = StoppingRule{};
  o.rule.eps = 1e-3;
  const ChannelResult reference = compressChannel(p.grid, base, o);
  REQUIRE(reference.stats.metTarget);
  for (float scale : {1e-30f, 1e30f}) {
    CAPTURE(scale);
    std::vector<float> scaled = base;
    for (float& v : scaled) v *= scale;
    const ChannelResult r = compressChannel(p.grid, scaled, o);
    CHECK(r.stats.metTarget);
    CHECK(r.terms.terms() == reference.terms.terms());
    CHECK(std::isfinite(r.stats.residualSquared));
  }
}
