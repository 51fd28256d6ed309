#include "bench/report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <tuple>

#include <opencv2/imgcodecs.hpp>

#include "acquire/acquire.h"
#include "base/atomic_file.h"
#include "base/error.h"
#include "base/progress.h"
#include "bench/held_back.h"
#include "bench/percentile.h"
#include "bench/render_bench.h"
#include "bench/report_plots.h"
#include "capture/synth/synth.h"
#include "compress/polygon_compressor.h"
#include "engine/render/database_source.h"
#include "engine/render/texture_source.h"
#include "engine/vk/device.h"
#include "format/btf_database.h"
#include "format/model_format.h"

namespace btfx::bench {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double kPaperRss = 15.0;

struct MethodSpec {
  const char* name;
  format::Method method;
  compress::ColourSpace colour = compress::ColourSpace::Rgb;
  bool refine = false, weighted = false;
  bool factorDc = false, fewerBits = false;
  bool best = false; // per polygon, the fewest bytes of colour and of svd, tpe3 and tpe4 per tensor (`.method` only names the row's base)
  bool zstd = false; // factor blocks entropy-coded (Model::entropyCoded); bytes count the coded blocks
  // In the default method list. False for the rows that are asked for by name only (--methods): with
  // them the full report would outrun its 30 minutes.
  bool byDefault = true;
};

const MethodSpec kMethods[] = {
    {.name = "svd", .method = format::Method::Svd},
    {.name = "tpe3", .method = format::Method::Tpe3},
    {.name = "tpe4", .method = format::Method::Tpe4},
    {.name = "tucker", .method = format::Method::Tucker},
    {.name = "tpe3+lumchroma", .method = format::Method::Tpe3, .colour = compress::ColourSpace::LumChroma},
    {.name = "tpe3+refine", .method = format::Method::Tpe3, .refine = true},
    {.name = "tpe3+weighted", .method = format::Method::Tpe3, .weighted = true},
    {.name = "tpe3+dcfactored", .method = format::Method::Tpe3, .factorDc = true},
    {.name = "tpe3+bits", .method = format::Method::Tpe3, .fewerBits = true},
    // Every compactness option at once: lum/chroma, a factored DC, the fewest bits.
    {.name = "tpe3+compact", .method = format::Method::Tpe3, .colour = compress::ColourSpace::LumChroma, .factorDc = true, .fewerBits = true},
    // The same with ALS refinement (the fewest refined terms that meet the rule).
    {.name = "tpe3+compact+refine", .method = format::Method::Tpe3, .colour = compress::ColourSpace::LumChroma, .refine = true, .factorDc = true, .fewerBits = true, .byDefault = false},
    // The smallest model btfx makes: every compactness option, the best method per tensor, zstd-coded.
    {.name = "best+compact+zstd", .method = format::Method::Tpe3, .colour = compress::ColourSpace::LumChroma, .factorDc = true, .fewerBits = true, .best = true, .zstd = true, .byDefault = false},
    {.name = "best+compact+refine+zstd", .method = format::Method::Tpe3, .colour = compress::ColourSpace::LumChroma, .refine = true, .factorDc = true, .fewerBits = true, .best = true, .zstd = true, .byDefault = false},
    // Colour as a fourth mode (compress/colour_mode.h): one texel x view x light x colour tensor per polygon.
    {.name = "tpe3+colour", .method = format::Method::Colour},
    // The same with a factored DC, the fewest bits and zstd.
    {.name = "colour+compact+zstd", .method = format::Method::Colour, .factorDc = true, .fewerBits = true, .zstd = true, .byDefault = false},
};

const MethodSpec& methodSpec(const std::string& name) {
  for (const MethodSpec& m : kMethods)
    if (name == m.name) return m;
  std::string known;
  for (const MethodSpec& m : kMethods) known += std::string(known.empty() ? "" : ", ") + m.name;
  throw Failure(inputError("", "--methods", "unknown method " + name + " (" + known + ")"));
}


ReportAcquisition acquisitionRow(const acquire::AcquireReport& r, int size) {
  ReportAcquisition a;
  a.imageSize = size;
  a.images = r.images;
  a.missingImages = r.missingImages;
  a.polygons = r.textures.polygons;
  a.scan = r.geometry.scanUsed;
  if (r.truth) {
    a.hullChamferPercent = r.truth->hull.percent();
    a.meshChamferPercent = r.truth->mesh.percent();
    a.textureRmsCodes = r.truth->textures.rmsCodes;
    a.missingFraction = r.truth->textures.missingFraction;
  }
  a.seconds = r.totalSeconds;
  a.peakMiB = r.peakMiB;
  a.stages = r.stages;
  for (const acquire::StageMeasure& s : r.stages) a.cpuSeconds += s.cpuSeconds;
  return a;
}

// The sum of squares of every colour sample of the database (missing textures are zeros, as the
// compressors pack them): the ||A||^2 of the approximation rate.
double databaseSquared(format::DatabaseReader& db) {
  double sum = 0;
  for (size_t p = 0; p < db.info().polygonCount(); ++p) {
    const format::PolygonTextures t = db.read(p).take();
    for (float v : t.values) sum += double(v) * double(v);
  }
  return sum;
}

// A raw database of the listed polygons of `db`, in that order (its mesh keeps every vertex).
void writeSubsetDatabase(format::DatabaseReader& db, std::span<const size_t> polygons, const fs::path& path) {
  format::DatabaseInfo info = db.info();
  info.mesh.indices.clear();
  for (size_t p : polygons)
    for (size_t k = 0; k < 3; ++k) info.mesh.indices.push_back(db.info().mesh.indices[3 * p + k]);
  format::DatabaseWriter writer(path, info);
  for (size_t p : polygons) writer.write(db.read(p).take());
  writer.commit();
}

struct Rendered {
  std::vector<TruthRender> renders;
  std::vector<cv::Mat> images() const {
    std::vector<cv::Mat> out;
    for (const TruthRender& r : renders) out.push_back(r.composed);
    return out;
  }
};

// Renders the views that `pick` selects (the others get an empty render).
template <typename Pick>
Rendered renderViews(const engine::Device& device, engine::TextureSource& source, const std::vector<TruthView>& views,
                     engine::RenderPath path, Pick&& pick, Progress* progress = nullptr) {
  Rendered out;
  FidelityOptions o;
  o.path = path;
  for (const TruthView& v : views) {
    out.renders.push_back(pick(v) ? renderTruthView(device, source, v, o) : TruthRender{});
    if (progress && pick(v)) progress->advance();
  }
  return out;
}

// Views restricted to those `pick` selects, with their renders and reference images, for compareRenders.
template <typename Pick>
FidelityReport compareSubset(const std::vector<TruthView>& views, const Rendered& drawn, const std::vector<cv::Mat>* against,
                             const std::string& name, Pick&& pick) {
  std::vector<TruthView> v;
  std::vector<TruthRender> r;
  std::vector<cv::Mat> a;
  for (size_t i = 0; i < views.size(); ++i)
    if (pick(views[i])) {
      v.push_back(views[i]);
      r.push_back(drawn.renders[i]);
      if (against) a.push_back((*against)[i]);
    }
  return compareRenders(v, r, name, against ? &a : nullptr);
}

bool isLattice(const TruthView& v) { return v.group == FidelityGroup::Captured || v.group == FidelityGroup::HeldBack; }
bool isCaptured(const TruthView& v) { return v.group == FidelityGroup::Captured; }
bool any(const TruthView&) { return true; }

// Mean PSNR of the held-back renders against the capture's own photographs at those slots.
double photographPsnr(const std::vector<TruthView>& views, const Rendered& drawn, const fs::path& capture) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    if (views[i].group != FidelityGroup::HeldBack || !views[i].slot) continue;
    const fs::path photo = slotImage(capture, *views[i].slot);
    const cv::Mat image = cv::imread(photo.string(), cv::IMREAD_COLOR);
    if (image.empty() || image.size() != drawn.renders[i].composed.size())
      throw Failure(inputError(photo.string(), "", "cannot read the held-back slot's photograph as an 8-bit image of the view's size"));
    sum += compareMasked(drawn.renders[i].composed, image, views[i].mask).psnr;
    ++n;
  }
  return n ? sum / double(n) : 0;
}

compress::CompressOptions compressOptions(const MethodSpec& m, double threshold) {
  compress::CompressOptions o;
  o.channel = compress::paperChannelOptions(m.method);
  o.channel.rule.rssPerTexture = kPaperRss * std::sqrt(threshold);
  o.channel.refine = m.refine;
  o.channel.factorDc = m.factorDc;
  o.channel.fewerBits = m.fewerBits;
  o.channel.entropyCoded = m.zstd;
  o.channel.missing = m.weighted ? compress::MissingMode::Weighted : compress::MissingMode::Dc;
  o.colourSpace = m.colour;
  o.best = m.best;
  return o;
}

// compressDatabase's model as the row stores it: entropy-coded where the row asks.
format::Model compressRowModel(format::DatabaseReader& db, const MethodSpec& m, double threshold,
                               const std::function<void()>& progress, compress::CompressTimings* timings) {
  format::Model model = compress::compressDatabase(db, compressOptions(m, threshold), progress, timings);
  model.entropyCoded = m.zstd;
  return model;
}

ReportCompression compressionRow(const MethodSpec& m, double threshold, const format::Model& model,
                                 const compress::CompressTimings& timings, double dataSquared, size_t databaseBytes) {
  ReportCompression r;
  r.method = m.name;
  r.threshold = threshold;
  r.rssPerTexture = kPaperRss * std::sqrt(threshold);
  r.polygons = model.polygonCount();
  r.tensors = model.tensors.size();
  double terms = 0, bytes = 0, residual = 0, target = 0, cpu = 0;
  for (const format::ModelChannel& t : model.tensors) {
    const double k = t.method == format::Method::Tucker ? double(t.tucker.ranks[0]) : double(t.terms.terms());
    terms += k;
    bytes += double(compress::storedBytes(t));
    residual += t.residualSquared, target += t.targetSquared;
    r.nonConverged += t.nonConverged;
    r.unmet += t.residualSquared > t.targetSquared ? 1 : 0;
  }
  for (const std::optional<format::ModelChannel>& a : model.alpha)
    if (a) {
      bytes += double(compress::storedBytes(*a));
      r.nonConverged += a->nonConverged;
      r.unmet += a->residualSquared > a->targetSquared ? 1 : 0;
    }
  for (double s : timings.polygonCpuSeconds) cpu += s;
  r.terms = r.tensors ? terms / double(r.tensors) : 0;
  r.modelBytes = double(format::encodeModel(model).size());
  if (model.entropyCoded) { // zstd codes only the factor blocks: take off what it saved
    format::Model plain = model;
    plain.entropyCoded = false;
    bytes -= double(format::encodeModel(plain).size()) - r.modelBytes;
  }
  r.bytesPerPolygon = r.polygons ? bytes / double(r.polygons) : 0;
  r.ratioToDatabase = r.modelBytes > 0 ? double(databaseBytes) / r.modelBytes : 0;
  r.cpuMsPerPolygon = r.polygons ? 1e3 * cpu / double(r.polygons) : 0;
  r.wallSeconds = timings.wallSeconds;
  r.termsPerSecondPerCore = cpu > 0 ? terms / cpu : 0;
  r.approximationRate = dataSquared > 0 ? std::sqrt(residual / dataSquared) : 0;
  r.residualToTarget = target > 0 ? residual / target : 0;
  return r;
}

ReportRenderError errorRow(const std::string& method, engine::RenderPath path, FidelityGroup g, const FidelityReport& truth,
                           const FidelityReport* database) {
  ReportRenderError e;
  e.method = method;
  e.path = engine::renderPathName(path);
  e.group = g;
  e.frames = truth.groups[int(g)].frames;
  e.psnrTruth = truth.groups[int(g)].meanPsnr;
  e.ssimTruth = truth.groups[int(g)].meanSsim;
  if (database) {
    e.psnrDatabase = database->groups[int(g)].meanPsnr;
    e.ssimDatabase = database->groups[int(g)].meanSsim;
  }
  return e;
}

double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

// The render benchmark's options for each path at w x h: the decode path's frames are cheap, the
// factored path's take up to seconds, so it times fewer (ReportOptions::factoredFrames).
std::vector<RenderBenchOptions> benchOptions(const ReportOptions& o, int w, int h, const std::vector<std::string>& cameras) {
  RenderBenchOptions decode;
  decode.width = w, decode.height = h;
  decode.cameras = cameras;
  decode.paths = {"decode"};
  decode.frames = o.frames;
  decode.warmup = o.quick ? 1 : 3;
  RenderBenchOptions factored = decode;
  factored.paths = {"factored"};
  factored.frames = o.factoredFrames;
  factored.warmup = 1;
  return {decode, factored};
}

} // namespace

const std::vector<std::string>& reportMethodNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const MethodSpec& m : kMethods)
      if (m.byDefault) n.push_back(m.name);
    return n;
  }();
  return names;
}

ReportOptions resolvedReportOptions(const ReportOptions& in) {
  ReportOptions o = in;
  if (o.size <= 0) o.size = o.quick ? 96 : 384;
  if (o.polygons <= 0) o.polygons = o.quick ? 60 : 300;
  if (o.sweepPolygons <= 0) o.sweepPolygons = o.quick ? 20 : 60;
  o.sweepPolygons = std::min(o.sweepPolygons, o.polygons);
  if (o.methods.empty()) o.methods = reportMethodNames();
  for (const std::string& m : o.methods) methodSpec(m);
  if (o.thresholds.empty()) o.thresholds = {4, 2, 1, 0.5, 0.25};
  for (double t : o.thresholds)
    if (!(t > 0 && t <= 1e4)) throw Failure(inputError("", "--thresholds", "each must be in (0, 10000], got " + std::to_string(t)));
  if (std::find(o.thresholds.begin(), o.thresholds.end(), 1.0) == o.thresholds.end()) o.thresholds.push_back(1.0);
  if (o.frames <= 0) o.frames = o.quick ? 2 : 10;
  if (o.repeats <= 0) o.repeats = o.quick ? 1 : 3;
  if (o.factoredFrames <= 0) o.factoredFrames = std::max(1, o.frames / 3);
  return o;
}

Report runReport(const ReportOptions& requested, const std::function<void(const std::string&)>& print) {
  const auto t0 = Clock::now();
  Report report;
  report.options = resolvedReportOptions(requested);
  const ReportOptions& o = report.options;
  const auto say = [&](const std::string& line) {
    char stamp[32];
    const int seconds = int(secondsSince(t0));
    std::snprintf(stamp, sizeof stamp, "[%2d:%02d] ", seconds / 60, seconds % 60);
    if (print) print(stamp + line);
  };
  if (o.out.empty()) throw Failure(inputError("", "-o", "the report folder is required"));
  const fs::path work = o.out / "work";
  fs::create_directories(work);
  // work/ holds captures and databases (gigabytes for the full report): gone when the run ends, whichever way.
  struct RemoveWork {
    fs::path dir;
    bool keep;
    ~RemoveWork() {
      std::error_code ec;
      if (!keep) fs::remove_all(dir, ec);
    }
  } removeWork{work, o.keepWork};

  if (!o.capture.empty() && !fs::exists(capture::truthFolderFor(o.capture) / "truth.json"))
    throw Failure(inputError((capture::truthFolderFor(o.capture) / "truth.json").string(), "",
                             "the capture's ground truth is missing (btfx synth writes DIR-truth beside DIR)"));
  engine::DeviceOptions deviceOptions;
  deviceOptions.validation = o.validation || engine::kValidationByDefault;
  auto device = engine::Device::create(deviceOptions).take();
  report.deviceName = device->name();

  // The capture: the user's, or the object synthesised here at the report's size and at half of it.
  const std::string rig = o.quick ? "small" : "default";
  const auto synth = [&](const fs::path& dir, int size, bool views) {
    capture::SynthOptions s;
    s.object = o.object;
    s.output = dir;
    s.rig = rig;
    // Quick: no scan and a coarser true mesh, since decimating the scan and the hull is most of a small
    // acquisition (about 30 s each under the CI build's sanitizers).
    s.scan = !o.quick;
    s.width = s.height = size;
    if (o.quick) s.triangles = 1500;
    s.latticeViews = views ? (o.quick ? 4 : 12) : 0;
    s.novelViews = views ? (o.quick ? 2 : 6) : 0;
    capture::runSynth(s);
  };
  std::vector<std::pair<fs::path, int>> captures; // capture, image size; the first is the report's
  if (o.capture.empty()) {
    report.object = o.object + " (synthesised, " + rig + " rig)";
    say("synthesising the " + o.object + " on the " + rig + " rig at " + std::to_string(o.size) + " and " +
        std::to_string(o.size / 2) + " pixels");
    synth(work / "capture", o.size, true);
    synth(work / "capture-half", o.size / 2, false);
    captures = {{work / "capture", o.size}, {work / "capture-half", o.size / 2}};
  } else {
    report.object = o.capture.string();
    captures = {{o.capture, 0}};
  }
  report.capture = captures[0].first;
  report.truth = capture::truthFolderFor(report.capture);
  if (!fs::exists(report.truth / "truth.json"))
    throw Failure(inputError((report.truth / "truth.json").string(), "", "the capture's ground truth is missing (btfx synth writes DIR-truth beside DIR)"));

  // Every second lattice view is held back from acquisition; the others stay captured conditions.
  std::vector<TruthView> views = loadTruthViews(report.truth);
  std::vector<std::array<int, 4>> heldSlots;
  std::set<std::string> heldNames;
  size_t lattice = 0;
  for (const TruthView& v : views)
    if (v.group == FidelityGroup::Captured && v.slot) {
      if (lattice++ % 2 == 1) heldSlots.push_back(*v.slot), heldNames.insert(v.name), report.heldBackViews.push_back(v.name);
      else report.keptViews.push_back(v.name);
    }
  if (report.keptViews.empty() || report.heldBackViews.empty())
    throw Failure(inputError((report.truth / "truth.json").string(), "views",
                             "needs at least two lattice views (one kept, one held back); btfx synth --truth-views 2 or more"));
  for (TruthView& v : views)
    if (heldNames.count(v.name)) v.group = FidelityGroup::HeldBack;

  // Acquisition, held-back slots left out, at each size; the first database is the report's.
  const fs::path database = work / "object.btfdb";
  for (size_t i = 0; i < captures.size(); ++i) {
    const fs::path held = work / ("held-back-" + std::to_string(i));
    holdBack(captures[i].first, heldSlots, held);
    acquire::AcquireOptions a;
    a.geometry.targetPolygons = o.polygons;
    if (o.quick) a.geometry.hullResolution = 32; // a quarter of the hull's triangles to decimate
    a.truth = capture::truthFolderFor(captures[i].first);
    const fs::path db = i == 0 ? database : work / ("half-" + std::to_string(i) + ".btfdb");
    say("acquiring " + captures[i].first.string() + " (held-back slots left out)");
    const acquire::AcquireReport r = acquire::runAcquire(held, db, a);
    int size = captures[i].second;
    if (size == 0) size = int(views.front().view.camera.width);
    report.acquisitions.push_back(acquisitionRow(r, size));
    if (i > 0) fs::remove(db), fs::remove(acquire::meshPathFor(db));
  }
  // Each table's CSV is written as soon as it is complete: a run stopped early keeps what it measured.
  writeTextAtomic(o.out / "acquisition.csv", reportAcquisitionCsv(report));
  writeTextAtomic(o.out / "acquisition_stages.csv", reportAcquisitionStagesCsv(report));
  report.databaseBytes = size_t(fs::file_size(database));
  format::DatabaseReader db = format::DatabaseReader::open(database).take();
  report.databasePolygons = db.info().polygonCount();
  const double dataSquared = databaseSquared(db);

  // The raw database's renders: the reference compression is measured against.
  engine::DatabaseTextureSource dbSource(database);
  Rendered dbRendered;
  {
    Progress progress("database renders", views.size());
    dbRendered = renderViews(*device, dbSource, views, engine::RenderPath::Decode, any, &progress);
  }
  const std::vector<cv::Mat> dbImages = dbRendered.images();
  {
    const FidelityReport truth = compareRenders(views, dbRendered.renders, "database");
    for (int g = 0; g < kFidelityGroups; ++g)
      if (truth.groups[g].frames) {
        ReportRenderError e = errorRow("database", engine::RenderPath::Decode, FidelityGroup(g), truth, nullptr);
        if (FidelityGroup(g) == FidelityGroup::HeldBack) e.psnrPhotograph = photographPsnr(views, dbRendered, report.capture);
        report.errors.push_back(e);
      }
  }
  say("database: " + std::to_string(report.databasePolygons) + " polygons, " + std::to_string(report.databaseBytes >> 20) + " MiB");

  // The threshold sweep on polygons spread evenly over the mesh, against the raw database of just those,
  // over the true object's pixels they cover.
  std::vector<size_t> sample;
  const size_t sampled = std::min(size_t(o.sweepPolygons), report.databasePolygons);
  for (size_t i = 0; i < sampled; ++i) sample.push_back(i * report.databasePolygons / sampled);
  report.sweepPolygons = sample.size();
  const fs::path sweepDatabase = work / "sweep.btfdb";
  writeSubsetDatabase(db, sample, sweepDatabase);
  format::DatabaseReader sweepDb = format::DatabaseReader::open(sweepDatabase).take();
  const size_t sweepBytes = size_t(fs::file_size(sweepDatabase));
  const double sweepSquared = databaseSquared(sweepDb);
  std::vector<TruthView> sweepViews;
  std::vector<cv::Mat> sweepImages;
  {
    engine::DatabaseTextureSource source(sweepDatabase);
    const Rendered r = renderViews(*device, source, views, engine::RenderPath::Decode, isCaptured);
    for (size_t i = 0; i < views.size(); ++i)
      if (isCaptured(views[i])) {
        TruthView v = views[i];
        v.mask = cv::Mat(); // cv::Mat copies share pixels: a new mask, views[i] keeps its own
        cv::bitwise_and(views[i].mask, r.renders[i].coverage, v.mask);
        sweepViews.push_back(std::move(v));
        sweepImages.push_back(r.renders[i].composed);
      }
  }
  const auto measureRenders = [&](const format::Model& model, ReportCompression& row) {
    engine::ModelTextureSource source(*device, model);
    const Rendered r = renderViews(*device, source, sweepViews, engine::RenderPath::Decode, any);
    const FidelityReport vsDb = compareRenders(sweepViews, r.renders, row.method, &sweepImages);
    const FidelityReport vsTruth = compareRenders(sweepViews, r.renders, row.method);
    row.psnrVsDatabase = vsDb.groups[int(FidelityGroup::Captured)].meanPsnr;
    row.ssimVsDatabase = vsDb.groups[int(FidelityGroup::Captured)].meanSsim;
    row.psnrVsTruth = vsTruth.groups[int(FidelityGroup::Captured)].meanPsnr;
  };
  const auto sayRow = [&](const ReportCompression& row) {
    char line[256];
    std::snprintf(line, sizeof line, "%-15s x%-5.3g %4zu polygons %7.2f terms %9.0f B/polygon %8.2f ms CPU/polygon  ",
                  row.method.c_str(), row.threshold, row.polygons, row.terms, row.bytesPerPolygon, row.cpuMsPerPolygon);
    char error[64];
    std::snprintf(error, sizeof error, "%6.2f dB vs database", row.psnrVsDatabase);
    say(line + std::string(error));
  };
  for (const std::string& name : o.methods) {
    const MethodSpec& m = methodSpec(name);
    for (double threshold : o.thresholds) {
      compress::CompressTimings timings;
      const format::Model model = compressRowModel(sweepDb, m, threshold, {}, &timings);
      ReportCompression row = compressionRow(m, threshold, model, timings, sweepSquared, sweepBytes);
      measureRenders(model, row);
      sayRow(row);
      report.compression.push_back(row);
    }
  }

  // The models the rendering tables draw: every polygon, at the paper's threshold.
  std::map<std::string, format::Model> paperModels;
  for (const std::string& name : o.methods) {
    const MethodSpec& m = methodSpec(name);
    compress::CompressTimings timings;
    format::Model model;
    {
      Progress progress("compress " + name, report.databasePolygons);
      model = compressRowModel(db, m, 1.0, [&] { progress.advance(); }, &timings);
    }
    ReportCompression row = compressionRow(m, 1.0, model, timings, dataSquared, report.databaseBytes);
    row.sweep = false;
    const Rendered r = [&] {
      engine::ModelTextureSource source(*device, model);
      return renderViews(*device, source, views, engine::RenderPath::Decode, isCaptured);
    }();
    const FidelityGroupSummary vsDb = compareSubset(views, r, &dbImages, name, isCaptured).groups[int(FidelityGroup::Captured)];
    row.psnrVsDatabase = vsDb.meanPsnr;
    row.ssimVsDatabase = vsDb.meanSsim;
    row.psnrVsTruth = compareSubset(views, r, nullptr, name, isCaptured).groups[int(FidelityGroup::Captured)].meanPsnr;
    sayRow(row);
    report.compression.push_back(row);
    paperModels.emplace(name, std::move(model));
  }
  writeTextAtomic(o.out / "compression.csv", reportCompressionCsv(report));

  // Rendering: image error per method and path at every condition, against the truth and the database.
  for (const auto& [name, model] : paperModels) {
    engine::ModelTextureSource source(*device, model);
    for (engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored}) {
      const Rendered r = renderViews(*device, source, views, path, any);
      const FidelityReport truth = compareRenders(views, r.renders, name);
      const FidelityReport vsDb = compareRenders(views, r.renders, name, &dbImages);
      for (int g = 0; g < kFidelityGroups; ++g)
        if (truth.groups[g].frames) {
          ReportRenderError e = errorRow(name, path, FidelityGroup(g), truth, &vsDb);
          if (FidelityGroup(g) == FidelityGroup::HeldBack) e.psnrPhotograph = photographPsnr(views, r, report.capture);
          report.errors.push_back(e);
        }
    }
    say("rendered " + name + " at " + std::to_string(views.size()) + " conditions, both paths");
  }
  writeTextAtomic(o.out / "render_error.csv", reportErrorCsv(report));

  // Rendering speed: every model at 1280x720 and at the capture's size, repeats interleaved over methods.
  const int captureSize = report.acquisitions.front().imageSize;
  const std::pair<int, int> sizes[] = {{1280, 720}, {captureSize, captureSize}};
  using TimingKey = std::tuple<std::string, std::string, std::string, int, int>; // method, path, camera, size
  std::map<TimingKey, std::vector<RenderBenchRow>> runs;
  for (int rep = 0; rep < o.repeats; ++rep)
    for (const auto& [name, model] : paperModels)
      for (const auto& [w, h] : sizes) {
        for (const RenderBenchOptions& b : benchOptions(o, w, h, {"still", "moving"})) {
          const RenderBenchResult result = runRenderBench(*device, model, b);
          for (const RenderBenchRow& row : result.rows) runs[{name, row.path, row.camera, w, h}].push_back(row);
        }
      }
  for (const auto& [key, rows] : runs) {
    ReportRenderTiming t;
    std::tie(t.method, t.path, t.camera, t.width, t.height) = key;
    t.repeats = rows.size();
    std::vector<double> medians;
    for (const RenderBenchRow& r : rows) medians.push_back(r.medianMs);
    t.medianMs = median(medians);
    t.minMs = *std::min_element(medians.begin(), medians.end());
    t.maxMs = *std::max_element(medians.begin(), medians.end());
    const RenderBenchRow& mid = *std::min_element(rows.begin(), rows.end(), [&](const RenderBenchRow& x, const RenderBenchRow& y) {
      return std::abs(x.medianMs - t.medianMs) < std::abs(y.medianMs - t.medianMs);
    });
    t.p90Ms = mid.p90Ms, t.planMs = mid.planMs, t.gpuMs = mid.gpuMs, t.gpuMiB = mid.gpuMiB;
    t.decodeGpuMs = mid.decodeGpuMs, t.drawGpuMs = mid.drawGpuMs;
    t.texelsPerSecond = mid.coldMs > 0 ? mid.coldDecoded * double(db.info().grid.texels) / (1e-3 * mid.coldMs) : 0;
    report.timings.push_back(t);
  }
  writeTextAtomic(o.out / "rendering.csv", reportTimingCsv(report));
  say("timed " + std::to_string(paperModels.size()) + " models on both paths, " + std::to_string(o.repeats) + " repeats");

  // Frame time against error as tpe3's terms are cut (the model a looser rule would give).
  if (const auto found = paperModels.find("tpe3"); found != paperModels.end()) {
    size_t most = 0;
    for (const format::ModelChannel& t : found->second.tensors) most = std::max(most, t.terms.terms());
    std::vector<size_t> caps;
    for (size_t k = 1; k < most; k *= 2) caps.push_back(k);
    caps.push_back(0);
    for (size_t cap : caps) {
      const format::Model m = cap ? truncatedModel(found->second, cap) : found->second;
      double terms = 0;
      for (const format::ModelChannel& t : m.tensors) terms += double(t.terms.terms());
      terms /= double(std::max<size_t>(m.tensors.size(), 1));
      engine::ModelTextureSource source(*device, m);
      RenderBenchResult timing;
      for (const RenderBenchOptions& b : benchOptions(o, 1280, 720, {"still"})) {
        RenderBenchResult r = runRenderBench(*device, m, b);
        timing.rows.insert(timing.rows.end(), r.rows.begin(), r.rows.end());
      }
      for (engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored}) {
        const Rendered r = renderViews(*device, source, views, path, isLattice);
        const FidelityReport f = compareSubset(views, r, nullptr, "tpe3", isLattice);
        ReportTermsPoint p;
        p.path = engine::renderPathName(path);
        p.cap = cap;
        p.terms = terms;
        std::vector<double> still;
        for (const RenderBenchRow& row : timing.rows)
          if (row.path == p.path && row.camera == "still") still.push_back(row.medianMs);
        p.ms = median(still);
        p.psnr = (f.groups[int(FidelityGroup::Captured)].meanPsnr * double(f.groups[int(FidelityGroup::Captured)].frames) +
                  f.groups[int(FidelityGroup::HeldBack)].meanPsnr * double(f.groups[int(FidelityGroup::HeldBack)].frames)) /
                 double(std::max<size_t>(f.groups[int(FidelityGroup::Captured)].frames + f.groups[int(FidelityGroup::HeldBack)].frames, 1));
        report.terms.push_back(p);
      }
    }
    say("tpe3 cut to " + std::to_string(caps.size() - 1) + " term counts");
  }
  device->throwOnValidationMessages();

  // The files.
  writeTextAtomic(o.out / "terms.csv", reportTermsCsv(report));
  report.plots = drawReportPlots(report, o.out);
  report.seconds = secondsSince(t0);
  writeTextAtomic(o.out / "report.md", formatReportMarkdown(report));
  return report;
}

} // namespace btfx::bench
