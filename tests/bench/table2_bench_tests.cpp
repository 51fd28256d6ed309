#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bench/table2_bench.h"
#include "support/test_data.h"

using namespace btfx;
using namespace btfx::bench;

namespace {

TensorResult unit(double terms, double seconds, double bytes, double ratio) {
  TensorResult u;
  u.terms = terms;
  u.seconds = seconds;
  u.bytes = bytes;
  u.fileBytes = bytes + 10;
  u.iterations = 2 * terms;
  u.residualToTarget = ratio;
  u.approximationRate = ratio / 100;
  u.phaseSeconds[compress::PhaseExpand] = seconds / 2;
  u.presentSquared = 4 * terms;
  u.presentSamples = terms;
  return u;
}

BenchOptions smallOptions(std::vector<std::string> methods, size_t polygons = 1) {
  BenchOptions o;
  o.data = test::smallBtf();
  o.polygons = polygons;
  o.plainPolygons = 1;
  o.threads = 1;
  o.methods = std::move(methods);
  return o;
}

const BenchRow* find(const std::vector<BenchRow>& rows, const std::string& method) {
  const auto it = std::find_if(rows.begin(), rows.end(), [&](const BenchRow& r) { return r.method == method; });
  return it == rows.end() ? nullptr : &*it;
}

} // namespace

TEST_CASE("table2: a row's statistics are averages per channel tensor, error ratios per unit, rates over the sums") {
  const std::vector<TensorResult> units = {unit(10, 0.5, 1000, 0.8), unit(30, 1.5, 3000, 1.0)};
  const BenchRow r = summariseRow("tpe3", 488, units);
  CHECK(r.method == "tpe3");
  CHECK(r.tensors == 2);
  CHECK(r.bytesPerTerm == 488);
  CHECK(r.averageTerms == 20);
  CHECK(r.averageBytes == 2000);
  CHECK(r.averageFileBytes == 2010);
  CHECK(r.msPerTensor == doctest::Approx(1000));
  CHECK(r.termsPerSecondPerCore == doctest::Approx(20));
  CHECK(r.iterationsPerTerm == doctest::Approx(2));
  CHECK(r.residualToTarget == doctest::Approx(0.9));
  CHECK(r.approximationRate == doctest::Approx(0.009));
  CHECK(r.phaseMs[compress::PhaseExpand] == doctest::Approx(500));
  CHECK(r.presentRmse == doctest::Approx(2));
  CHECK(r.wallSeconds == 0); // the caller's
  CHECK(r.rateMin == 0);

  SUBCASE("a unit of several channels: sizes per channel tensor, ratios and (optionally) terms per unit") {
    std::vector<TensorResult> polygons = units;
    for (TensorResult& u : polygons) u.channels = 3;
    const BenchRow perChannel = summariseRow("lum", 488, polygons);
    CHECK(perChannel.tensors == 6);
    CHECK(perChannel.averageTerms == doctest::Approx(40.0 / 6));
    CHECK(perChannel.averageBytes == doctest::Approx(4000.0 / 6));
    CHECK(perChannel.residualToTarget == doctest::Approx(0.9));
    const BenchRow perUnit = summariseRow("colour", 488, polygons, TermsPer::Unit);
    CHECK(perUnit.averageTerms == 20);
    CHECK(perUnit.averageBytes == doctest::Approx(4000.0 / 6));
  }
  SUBCASE("no units: an empty row, not a division by zero") {
    const BenchRow empty = summariseRow("none", 0, {});
    CHECK(empty.tensors == 0);
    CHECK(empty.averageTerms == 0);
    CHECK(!std::isnan(empty.msPerTensor));
  }
}

TEST_CASE("table2: repeats give the median run by speed, the range of speeds and the first run's captured error") {
  std::vector<BenchRow> runs(3);
  const double rates[] = {5, 1, 3};
  for (size_t i = 0; i < 3; ++i) {
    runs[i].method = "svd";
    runs[i].termsPerSecondPerCore = rates[i];
    runs[i].wallSeconds = rates[i];
  }
  runs[0].presentRmse = 1.25;
  const BenchRow r = medianRun(runs);
  CHECK(r.termsPerSecondPerCore == 3);
  CHECK(r.wallSeconds == 3);
  CHECK(r.rateMin == 1);
  CHECK(r.rateMax == 5);
  CHECK(r.presentRmse == 1.25);
}

TEST_CASE("table2: a row made from others is left out, saying so, when the method list lacks its inputs") {
  CHECK(table2SkippedRows(smallOptions({})).empty());
  CHECK(table2SkippedRows(smallOptions({"svd", "tpe3", "tpe4"})).empty());
  CHECK(table2SkippedRows(smallOptions({"tucker"})).empty()); // none of best-of's inputs: nothing to miss

  const std::vector<std::string> svdOnly = table2SkippedRows(smallOptions({"svd"}));
  REQUIRE(svdOnly.size() == 1);
  CHECK(svdOnly[0].find("best-of") != std::string::npos);
  CHECK(svdOnly[0].find("tpe3, tpe4") != std::string::npos);

  const std::vector<std::string> plain = table2SkippedRows(smallOptions({"tpe3-plain"}));
  REQUIRE(plain.size() == 1);
  CHECK(plain[0].find("tpe3@N") != std::string::npos);
}

TEST_CASE("table2: svd alone runs (no best-of row), and best-of and tpeN@M come from svd, tpe3 and tpe4's tensors") {
  const std::vector<BenchRow> svd = runTable2(smallOptions({"svd"}));
  REQUIRE(svd.size() == 1);
  CHECK(svd[0].method == "svd");
  CHECK(svd[0].tensors == 3);

  size_t steps = 0;
  const BenchOptions three = smallOptions({"svd", "tpe3", "tpe4"}, 2);
  const std::vector<BenchRow> rows = runTable2(three, [&](size_t done, size_t total) {
    CHECK(total == table2Steps(three));
    steps = done;
  });
  CHECK(steps == table2Steps(three));
  std::vector<std::string> names;
  for (const BenchRow& r : rows) names.push_back(r.method);
  CHECK(names == std::vector<std::string>{"svd", "tpe3", "tpe4", "tpe3@1", "tpe4@1", "best-of"});
  const BenchRow* best = find(rows, "best-of");
  REQUIRE(best);
  CHECK(best->tensors == 6);
  for (const char* m : {"svd", "tpe3", "tpe4"}) {
    CHECK(find(rows, m)->unmet == 0);
    CHECK(best->averageBytes <= find(rows, m)->averageBytes);
  }
  CHECK(best->msPerTensor > 0);
  const BenchRow* subset = find(rows, "tpe3@1");
  CHECK(subset->tensors == 3);
  CHECK(subset->bytesPerTerm == find(rows, "tpe3")->bytesPerTerm);
  CHECK(subset->averageFileBytes == 0); // size and speed only
}

TEST_CASE("table2: every method alone and every pair of methods runs, each row it asks for present once") {
  // The rows `btfx bench compress --methods` offers (cli/cmd_bench.cpp); a pair may add rows made from
  // its two (best-of, tpeN@M), never lose one. In process, on the small grid: the CLI's own list is run
  // alone by tests/cli/every_option.sh.
  const std::vector<std::string> methods = {"svd",         "svd+dc",      "tpe3",        "tpe3-plain",     "tpe4",
                                            "tpe4-plain",  "tpe3-f64",    "tpe4-f64",    "tpe3+refine",    "tpe4+refine",
                                            "tpe3+colour", "tpe3+lumchroma", "tpe3+weighted", "tpe4+weighted", "tucker"};
  for (size_t i = 0; i < methods.size(); ++i)
    for (size_t j = i + 1; j < methods.size(); ++j) {
      CAPTURE(methods[i]);
      CAPTURE(methods[j]);
      const std::vector<BenchRow> rows = runTable2(smallOptions({methods[i], methods[j]}));
      for (const std::string& m : {methods[i], methods[j]}) {
        size_t found = 0;
        for (const BenchRow& r : rows) found += r.method == m;
        CHECK(found == 1);
      }
      CHECK_FALSE(formatTable2(rows).empty());
    }
}
