#pragma once
// `btfx bench report`: speed against error, end to end, for the choices a user makes. On one synthetic
// capture (the default-rig post box, or a capture of the user's with its DIR-truth beside it), with some
// lattice slots held back from acquisition (held_back.h):
//   acquisition  hull and scan Chamfer against the true mesh, texture error, missing share, time, CPU
//                time and peak memory per stage, at two image sizes;
//   compression  every method over a sweep of stopping-rule thresholds: bytes, ratio to the raw
//                database, CPU time, terms, non-converged searches, tensor error, and the rendered
//                image's PSNR at captured conditions against the raw database's render (compression
//                alone) and against the truth;
//   rendering    per method and path at 1280x720 and at the capture's size: ms per frame still and
//                moving (median over repeats, with min and max), planning and GPU shares, decode rate,
//                GPU memory; the image error at held-back and off-lattice conditions against the truth,
//                the raw database's render and (held back) the photographs; ms per frame against error as
//                terms are cut.
// Written to the output folder: report.md, one CSV per table, PNG plots drawn by gnuplot (report_plots.h).
// A benchmark, not a test: it times. checkReport says whether a written report is complete.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "acquire/stage_meter.h"
#include "bench/fidelity.h"

namespace btfx::bench {

struct ReportOptions {
  std::filesystem::path out;
  bool quick = false;             // the small rig, small images, few polygons and frames: a smoke run
  std::string object = "postbox"; // the built-in object synthesised when `capture` is empty
  std::filesystem::path capture;  // a synthetic capture set with its DIR-truth beside it (btfx synth)
  int size = 0;                   // capture image size when synthesising (0: 384, quick 96)
  int polygons = 0;               // polygons of the acquired mesh (0: 300, quick 60)
  // The threshold sweep runs on this many polygons spread evenly over the mesh (a database of just those):
  // tight thresholds cost seconds a polygon (0: 60, quick 20). The models the rendering tables draw are
  // compressed whole, at the paper's threshold.
  int sweepPolygons = 0;
  // Methods (reportMethodNames and the opt-in rows); empty: the defaults.
  std::vector<std::string> methods;
  // Multiples of the paper's squared-error target ((15 per texture)^2 x textures): empty gives
  // 4, 2, 1, 1/2, 1/4, i.e. an RSS per texture of 30, 21.2, 15, 10.6 and 7.5.
  std::vector<double> thresholds;
  int frames = 0, repeats = 0; // timed frames per render row and repeats of the timing (0: 10 and 3, quick 2 and 1)
  // Timed frames per factored-path row (0: a third of `frames`, at least 1): its frames take 0.1 to 3 s
  // where the decode path's take 5 to 40 ms, and their spread is small.
  int factoredFrames = 0;
  bool validation = false;
  bool keepWork = false;       // keep work/ (captures, databases) after the run
};

// What the defaults above resolve to.
ReportOptions resolvedReportOptions(const ReportOptions& options);

// The report's default method rows: svd, tpe3, tpe4, tucker, tpe3+lumchroma, tpe3+refine,
// tpe3+weighted, tpe3+dcfactored, tpe3+bits, tpe3+compact (lum/chroma, factored DC and fewest bits; models
// the engine draws) and tpe3+colour (colour as a fourth mode: a benchmark row of
// table2_bench.h, rate and tensor error only). Asked for by name (--methods), not by default: tpe3+compact+refine (compact with ALS refinement),
// best+compact+zstd (compact, the best method per tensor, zstd-coded factor blocks) and
// best+compact+refine+zstd.
const std::vector<std::string>& reportMethodNames();

struct ReportAcquisition {
  int imageSize = 0;
  size_t images = 0, missingImages = 0, polygons = 0;
  bool scan = false;
  double hullChamferPercent = 0, meshChamferPercent = 0; // of the true mesh's radius
  double textureRmsCodes = 0, missingFraction = 0;
  double seconds = 0, cpuSeconds = 0, peakMiB = 0;
  std::vector<acquire::StageMeasure> stages;
};

struct ReportCompression {
  std::string method;
  bool sweep = true;             // a row of the sweep's polygons; false: the whole database (rendering's models)
  double threshold = 1, rssPerTexture = 15; // multiple of the paper's squared target, and its RSS per texture
  size_t polygons = 0, tensors = 0;
  double terms = 0;              // per channel tensor (Tucker: its texel basis size)
  double bytesPerPolygon = 0;    // stored bytes of every channel and alpha, per polygon
  double modelBytes = 0;         // the model file's bytes
  double ratioToDatabase = 0;    // raw database file bytes over model file bytes
  double cpuMsPerPolygon = 0, wallSeconds = 0, termsPerSecondPerCore = 0;
  size_t nonConverged = 0, unmet = 0; // power searches at the iteration cap; tensors short of the rule
  double approximationRate = 0;  // sqrt(sum ||R||^2 / sum ||A||^2) over the colour tensors
  double residualToTarget = 0;   // sum ||R||^2 / sum of the rule's targets
  // Captured conditions, decode path, over the true object's pixels the row's polygons cover.
  double psnrVsDatabase = 0, ssimVsDatabase = 0, psnrVsTruth = 0;
};

struct ReportRenderTiming {
  std::string method, path, camera; // camera: still or moving
  int width = 0, height = 0;
  size_t repeats = 0;
  double medianMs = 0, minMs = 0, maxMs = 0; // the median frame of each repeat: their median, min, max
  double p90Ms = 0, planMs = 0, gpuMs = 0;   // of the median repeat: planning (CPU), submission to completion
  double decodeGpuMs = 0, drawGpuMs = 0;     // of those, the decode's and the draw's GPU timestamps
  double texelsPerSecond = 0;                // decoded in the cold first frame (decode path)
  double gpuMiB = 0;
};

struct ReportRenderError {
  std::string method, path; // method "database": the raw database itself
  FidelityGroup group = FidelityGroup::Captured;
  size_t frames = 0;
  double psnrTruth = 0, ssimTruth = 0, psnrDatabase = 0, ssimDatabase = 0;
  double psnrPhotograph = 0; // held back only: against the capture's own (noisy) photographs
};

struct ReportTermsPoint {
  std::string path;
  size_t cap = 0;   // terms kept per tensor (0: the model as compressed)
  double terms = 0; // mean terms per tensor after the cut
  double ms = 0;    // still camera, 1280x720, median
  double psnr = 0;  // against the truth over the lattice views (captured and held back)
};

struct Report {
  ReportOptions options; // resolved
  std::string object, deviceName;
  std::filesystem::path capture, truth;
  size_t databaseBytes = 0, databasePolygons = 0, sweepPolygons = 0;
  std::vector<std::string> heldBackViews, keptViews;
  std::vector<ReportAcquisition> acquisitions;
  std::vector<ReportCompression> compression;
  std::vector<ReportRenderTiming> timings;
  std::vector<ReportRenderError> errors;
  std::vector<ReportTermsPoint> terms;
  std::vector<std::string> plots; // PNG files written, relative to the output folder
  double seconds = 0;
};

// Runs everything and writes the report; `print` (may be empty) gets a line as each part finishes.
Report runReport(const ReportOptions& options, const std::function<void(const std::string&)>& print = {});

// The report's text and tables (report_format.cpp).
std::string formatReportMarkdown(const Report& report);
std::string reportAcquisitionCsv(const Report& report);
std::string reportAcquisitionStagesCsv(const Report& report);
std::string reportCompressionCsv(const Report& report);
std::string reportTimingCsv(const Report& report);
std::string reportErrorCsv(const Report& report);
std::string reportTermsCsv(const Report& report);

// The files a report folder holds (report.md, the CSVs, the plots).
const std::vector<std::string>& reportFiles();

// What is wrong with a written report folder: a file missing or empty, a CSV without data rows or with
// an empty, NaN or infinite cell, a plot that is not a PNG, report.md naming a plot it lacks. Empty: complete.
std::vector<std::string> checkReport(const std::filesystem::path& dir);

} // namespace btfx::bench
