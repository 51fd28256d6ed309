#include <doctest/doctest.h>

#include <cmath>

#include "compress/channel_compressor.h"
#include "compress/polygon_compressor.h"
#include "compress/power_method.h"
#include "compress/refine.h"
#include "support/test_data.h"
#include "test_tensors.h"

using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;

TEST_CASE("ALS refinement recovers a non-orthogonal rank-3 tensor in 3 terms where greedy needs more") {
  const Expansion truth = test::lowRank({10, 8, 9}, {5.0, 4.0, 3.0}, false, 21);
  const Tensor a = test::toTensor(truth);
  const double target = 1e-8 * squaredNorm(a.data); // relative error 1e-4
  Expansion e(a.dims);
  PowerStats stats;
  expandPowerMethod(a, target, 60, PowerOptions{.maxIterations = 500, .tolerance = 1e-10}, e, stats);
  const size_t greedyTerms = e.terms();
  const double error = refineToFewestTerms(a, e, target, RefineOptions{.maxSweeps = 2000, .tolerance = 1e-16});
  MESSAGE("greedy " << greedyTerms << " terms, refined " << e.terms());
  CHECK(e.terms() == 3);
  CHECK(std::sqrt(error / squaredNorm(a.data)) < 1e-4);
  CHECK(error == doctest::Approx(residualSquared(a, e, e.terms())).epsilon(1e-9));
}

TEST_CASE("refinement never raises the error and needs no more terms than greedy on BTF data") {
  const PolygonTextures p = syntheticPolygon(btfx::test::smallBtf(), 4);
  ChannelOptions o = paperChannelOptions(Method::Tpe3);
  const ChannelResult greedy = compressChannel(p.grid, p.channel(0), o);
  o.refine = true;
  const ChannelResult refined = compressChannel(p.grid, p.channel(0), o);
  CHECK(refined.stats.metTarget);
  CHECK(refined.terms.terms() <= greedy.terms.terms());
  MESSAGE("tpe3 terms: greedy " << greedy.terms.terms() << ", refined " << refined.terms.terms());
}

TEST_CASE("the per-polygon method choice keeps the fewest bytes that meet the rule, coded bytes for a coded model") {
  const PolygonTextures p = syntheticPolygon(btfx::test::smallBtf(), 6);
  for (const bool coded : {false, true}) {
    CAPTURE(coded);
    ChannelOptions options = paperChannelOptions(Method::Tpe3);
    options.entropyCoded = coded;
    const std::vector<ModelChannel> best = compressPolygonBest(p, options, "p");
    const auto bytes = [&](const std::vector<ModelChannel>& channels) {
      size_t n = 0;
      for (const ModelChannel& c : channels) n += storedBytes(c, coded);
      return n;
    };
    for (const ModelChannel& c : best) CHECK(c.residualSquared <= c.targetSquared);
    for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4, Method::Colour}) {
      CAPTURE(methodName(m));
      CHECK(bytes(best) <= bytes(compressPolygon(p, paperChannelOptions(m), "p")));
    }
    // Where the polygon keeps per-channel tensors, each is the smallest of the three methods.
    if (best[0].method != Method::Colour)
      for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4}) {
        const std::vector<ModelChannel> one = compressPolygon(p, paperChannelOptions(m), "p");
        for (size_t c = 0; c < best.size(); ++c) CHECK(storedBytes(best[c], coded) <= storedBytes(one[c], coded));
      }
  }
}
