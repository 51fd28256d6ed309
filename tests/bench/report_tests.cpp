#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "base/error.h"
#include "bench/equal_psnr.h"
#include "bench/held_back.h"
#include "bench/report.h"
#include "capture/format/capture_set.h"
#include "capture/synth/synth.h"

using namespace btfx;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(BTFX_TEST_OUTPUT_DIR) / "bench" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A report with one row in every table, written as runReport writes it, with stand-in plots.
void writeSmallReport(const fs::path& dir) {
  bench::Report r;
  r.object = "test";
  r.heldBackViews = {"lattice_1"};
  r.keptViews = {"lattice_0"};
  bench::ReportAcquisition a;
  a.imageSize = 96;
  a.stages.push_back({"geometry", 1.0, 1.5, 100, true});
  r.acquisitions.push_back(a);
  bench::ReportCompression c;
  c.method = "tpe3";
  c.psnrVsDatabase = std::numeric_limits<double>::infinity(); // identical renders: written as 100 dB
  r.compression.push_back(c);
  bench::ReportRenderTiming t;
  t.method = "tpe3", t.path = "decode", t.camera = "still";
  r.timings.push_back(t);
  bench::ReportRenderError e;
  e.method = "tpe3", e.path = "decode", e.group = bench::FidelityGroup::HeldBack;
  r.errors.push_back(e);
  r.terms.push_back({"decode", 0, 4.5, 10, 30});
  write(dir / "compression.csv", bench::reportCompressionCsv(r));
  write(dir / "rendering.csv", bench::reportTimingCsv(r));
  write(dir / "render_error.csv", bench::reportErrorCsv(r));
  write(dir / "terms.csv", bench::reportTermsCsv(r));
  write(dir / "acquisition.csv", bench::reportAcquisitionCsv(r));
  write(dir / "acquisition_stages.csv", bench::reportAcquisitionStagesCsv(r));
  write(dir / "report.md", bench::formatReportMarkdown(r));
  for (const char* plot : {"rate_distortion", "rate_tensor", "compress_time", "frame_error"})
    write(dir / "plots" / (std::string(plot) + ".png"), std::string("\x89PNG\r\n\x1a\n", 8) + "not a real image");
}

bool mentions(const std::vector<std::string>& problems, const std::string& what) {
  for (const std::string& p : problems)
    if (p.find(what) != std::string::npos) return true;
  return false;
}

} // namespace

TEST_CASE("a written report is complete, and checkReport finds a NaN cell, a missing plot, a file that is not a PNG") {
  const fs::path dir = scratch("report") / "r";
  writeSmallReport(dir);
  const std::vector<std::string> ok = bench::checkReport(dir);
  CHECK_MESSAGE(ok.empty(), (ok.empty() ? "" : ok.front()));

  SUBCASE("NaN") {
    std::ifstream in(dir / "terms.csv");
    std::string header, row;
    std::getline(in, header), std::getline(in, row);
    in.close();
    write(dir / "terms.csv", header + "\n" + row.substr(0, row.rfind(',')) + ",nan\n");
    CHECK(mentions(bench::checkReport(dir), "terms.csv: row 1 column 5 is 'nan'"));
  }
  SUBCASE("a plot missing, which report.md shows") {
    fs::remove(dir / "plots/frame_error.png");
    const std::vector<std::string> problems = bench::checkReport(dir);
    CHECK(mentions(problems, "plots/frame_error.png: missing or empty"));
    CHECK(mentions(problems, "report.md: shows plots/frame_error.png, which is not there"));
  }
  SUBCASE("not a PNG") {
    write(dir / "plots/rate_tensor.png", "gnuplot: error");
    CHECK(mentions(bench::checkReport(dir), "plots/rate_tensor.png: not a PNG file"));
  }
  SUBCASE("a table with no rows") {
    write(dir / "rendering.csv", "method,path\n");
    CHECK(mentions(bench::checkReport(dir), "rendering.csv: no data rows"));
  }
}

TEST_CASE("held-back slots: the copy reads as a capture set with them missing; a slot already missing is refused") {
  const fs::path tmp = scratch("held-back");
  capture::SynthOptions s;
  s.output = tmp / "cap";
  s.rig = "small";
  s.width = s.height = 32;
  s.triangles = 1500;
  s.truth = false;
  capture::runSynth(s);
  const capture::CaptureSet original = capture::readCaptureSet(s.output).take();
  std::vector<capture::Slot> present;
  for (const capture::Slot& slot : original.rig.allSlots())
    if (!original.rig.isMissing(slot)) present.push_back(slot);
  REQUIRE(present.size() > 4);
  const std::array<int, 4> a{present[1].a, present[1].b, present[1].g, present[1].d};
  const std::array<int, 4> b{present[3].a, present[3].b, present[3].g, present[3].d};

  const bench::HeldBackCapture held = bench::holdBack(s.output, {a, b}, tmp / "held");
  const capture::CaptureSet copy = capture::readCaptureSet(held.capture).take();
  CHECK(copy.rig.missing.size() == original.rig.missing.size() + 2);
  CHECK(copy.rig.isMissing(present[1]));
  CHECK(copy.rig.isMissing(present[3]));
  CHECK_FALSE(copy.rig.isMissing(present[2]));
  CHECK(fs::exists(bench::slotImage(s.output, a)));
  CHECK_FALSE(fs::exists(bench::slotImage(held.capture, a)));

  const capture::Slot gone = original.rig.missing.front();
  try {
    bench::holdBack(s.output, {{gone.a, gone.b, gone.g, gone.d}}, tmp / "held2");
    FAIL("an already missing slot was held back");
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(std::string(f.what()).find("rig.json") != std::string::npos);
    CHECK(std::string(f.what()).find("missing already") != std::string::npos);
  }
}

TEST_CASE("sizes at equal image error interpolate the sweep log-linearly, bound from below, and say where they cannot") {
  const auto row = [](const std::string& method, double threshold, double psnr, double bytes) {
    bench::ReportCompression c;
    c.method = method, c.threshold = threshold, c.psnrVsDatabase = psnr, c.bytesPerPolygon = bytes;
    return c;
  };
  bench::Report r;
  r.compression = {row("svd", 4, 42, 500),  row("svd", 1, 46, 1000), row("m", 4, 41, 100), row("m", 1, 45, 200),
                   row("m", 0.5, 47, 400), row("loose", 4, 43, 250)};
  bench::ReportCompression whole = row("m", 1, 46, 10); // a whole-model row is not a sweep point
  whole.sweep = false;
  r.compression.push_back(whole);
  const std::optional<bench::EqualPsnrRatio> x1 = bench::smallerAtEqualPsnr(r.compression, "m", "svd", 1);
  REQUIRE(x1);
  CHECK(x1->ratio == doctest::Approx(1000 / std::sqrt(200.0 * 400.0))); // halfway between 45 and 47 dB
  CHECK_FALSE(x1->atLeast);
  CHECK(bench::smallerAtEqualPsnr(r.compression, "m", "svd", 4)->ratio == doctest::Approx(500 / (100 * std::pow(2.0, 0.25))));
  const std::optional<bench::EqualPsnrRatio> bound = bench::smallerAtEqualPsnr(r.compression, "loose", "svd", 4);
  REQUIRE(bound);
  CHECK(bound->atLeast); // its only point renders at 43 dB, above svd's 42
  CHECK(bound->ratio == doctest::Approx(2.0));
  CHECK_FALSE(bench::smallerAtEqualPsnr(r.compression, "loose", "svd", 1)); // 43 dB never reaches svd's 46
  CHECK_FALSE(bench::smallerAtEqualPsnr(r.compression, "m", "svd", 2));     // no svd row at x2
  const std::string md = bench::formatReportMarkdown(r);
  CHECK(md.find("At equal image error") != std::string::npos);
  CHECK(md.find("| m | 4.20x | 3.54x |") != std::string::npos);
  CHECK(md.find("| loose | >= 2.00x | - |") != std::string::npos);
}
