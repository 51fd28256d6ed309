#include <doctest/doctest.h>

#include <cmath>

#include "compress/channel_compressor.h"
#include "compress/polygon_compressor.h"
#include "bench/synthetic_btf.h"
#include "compress/tucker.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::compress;
using namespace btfx::format;
using namespace btfx::bench;

TEST_CASE("an exact multilinear rank (3, 2, 4) tensor is found with those ranks") {
  const std::vector<size_t> dims = {20, 12, 16};
  const size_t ranks[3] = {3, 2, 4};
  Tensor a(dims);
  // A core of full multilinear rank (no unfolding of it is rank-deficient).
  auto core = [](size_t k0, size_t k1, size_t k2) {
    return std::cos(1.0 + 2.1 * double(k0) + 3.7 * double(k1 * k1) + 1.3 * double(k2) + 0.7 * double(k0 * k2) +
                    1.9 * double(k0 * k1 * k2));
  };
  // a = sum_{k0,k1,k2} core[k0,k1,k2] sin((k0+1) i) cos((k1+1) j) sin((k2+1) l + 0.3), smooth random-ish.
  for (size_t i = 0; i < dims[0]; ++i)
    for (size_t j = 0; j < dims[1]; ++j)
      for (size_t l = 0; l < dims[2]; ++l) {
        double v = 0;
        for (size_t k0 = 0; k0 < ranks[0]; ++k0)
          for (size_t k1 = 0; k1 < ranks[1]; ++k1)
            for (size_t k2 = 0; k2 < ranks[2]; ++k2)
              v += core(k0, k1, k2) * std::sin(double(k0 + 1) * double(i) * 0.31) *
                   std::cos(double(k1 + 1) * double(j) * 0.43) * std::sin(double(k2 + 1) * double(l) * 0.27 + 0.3);
        a.data[(i * dims[1] + j) * dims[2] + l] = 100 * v;
      }
  TuckerStats stats;
  const double target = 1e-6 * squaredNorm(a.data);
  const QuantizedTucker t = compressTucker(a, target, stats);
  INFO("ranks " << t.ranks[0] << " " << t.ranks[1] << " " << t.ranks[2]);
  CHECK(t.ranks == std::vector<size_t>{3, 2, 4});
  CHECK(stats.residualSquared <= target);
  Tensor d = decodeTucker(t);
  double rss = 0;
  for (size_t i = 0; i < d.size(); ++i) rss += (d.data[i] - a.data[i]) * (d.data[i] - a.data[i]);
  CHECK(rss == doctest::Approx(stats.residualSquared));
}

TEST_CASE("tucker meets the paper's rule on BTF data after quantisation, and an all-zero tensor stays zero") {
  const SyntheticBtfOptions data = test::smallBtf();
  const PolygonTextures p = syntheticPolygon(data, 1);
  const ChannelResult r = compressChannel(p.grid, p.channel(0), paperChannelOptions(Method::Tucker), "t");
  CHECK(r.stats.metTarget);
  CHECK(r.tucker.ranks.size() == 3);
  const std::vector<double> got = decodeChannel(p.grid, r);
  double rss = 0;
  for (size_t k = 0; k < got.size(); ++k) rss += (got[k] - p.channel(0)[k]) * (got[k] - p.channel(0)[k]);
  CHECK(rss <= r.stats.targetSquared);
  MESSAGE("tucker ranks " << r.tucker.ranks[0] << " x " << r.tucker.ranks[1] << " x " << r.tucker.ranks[2] << ", "
                          << tuckerBytes(r.tucker) << " bytes");

  const std::vector<float> zeros(p.grid.textures() * p.grid.texels, 0.0f);
  const ChannelResult z = compressChannel(p.grid, zeros, paperChannelOptions(Method::Tucker), "z");
  for (double v : decodeChannel(p.grid, z)) REQUIRE(v == 0.0);
}
