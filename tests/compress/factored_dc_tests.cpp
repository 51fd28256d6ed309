#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "compress/channel_compressor.h"
#include "compress/factored_dc.h"
#include "compress/polygon_compressor.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;

namespace {

double squaredDistance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

} // namespace

TEST_CASE("a rank-2 DC is stored in 2 terms within its budget, a noisy one falls back to dense") {
  const size_t views = 36, lights = 72, texels = 136;
  std::vector<double> dc(views * lights);
  for (size_t v = 0; v < views; ++v)
    for (size_t l = 0; l < lights; ++l)
      dc[v * lights + l] = 120 + 40 * std::cos(0.2 * double(v)) * std::sin(0.1 * double(l)) + 10 * std::cos(0.05 * double(l));
  const double budget = 1.0 * double(texels);
  const QuantizedDc f = factorDc(dc, views, lights, texels, budget);
  REQUIRE(f.factored());
  CHECK(f.factors.terms() == 2);
  CHECK(dcBytes(f) < dcBytes(quantizeDc(dc)) / 10);
  CHECK(double(texels) * squaredDistance(dc, dequantizeDc(f)) <= budget);
  // The stored q is the factors' expansion: expanding again gives the same bytes.
  QuantizedDc again = f;
  again.q.clear();
  expandDc(again);
  CHECK(again.q == f.q);
  CHECK(again.scale == f.scale);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(0, 255);
  for (double& x : dc) x = noise(rng);
  const QuantizedDc dense = factorDc(dc, views, lights, texels, budget);
  CHECK_FALSE(dense.factored());
  CHECK(dense.q == quantizeDc(dc).q);
}

TEST_CASE("a factored DC keeps every channel within the rule and takes fewer bytes than a dense one") {
  const PolygonTextures p = test::smoothDcPolygon();
  ChannelOptions dense = paperChannelOptions(Method::Tpe3);
  ChannelOptions factored = dense;
  factored.factorDc = true;
  size_t factoredChannels = 0;
  for (size_t c = 0; c < 3; ++c) {
    const ChannelResult d = compressChannel(p.grid, p.channel(c), dense);
    const ChannelResult f = compressChannel(p.grid, p.channel(c), factored);
    CHECK(f.stats.metTarget);
    const double rss = squaredDistance(decodeChannel(p.grid, f), std::vector<double>(p.channel(c).begin(), p.channel(c).end()));
    CHECK(rss == doctest::Approx(f.stats.residualSquared).epsilon(1e-6));
    CHECK(rss <= f.stats.targetSquared);
    CHECK(dcBytes(f.dc) <= dcBytes(d.dc));
    factoredChannels += f.dc.factored() ? 1 : 0;
    MESSAGE("channel " << c << ": DC " << dcBytes(d.dc) << " -> " << dcBytes(f.dc) << " bytes (" << f.dc.factors.terms()
                       << " terms), AC terms " << d.terms.terms() << " -> " << f.terms.terms());
  }
  CHECK(factoredChannels > 0);
}
