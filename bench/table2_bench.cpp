#include "bench/table2_bench.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <optional>

#include "format/btf_database.h"
#include "compress/colour_mode.h"
#include "compress/colour_space.h"
#include "base/cpu_time.h"
#include "compress/missing.h"
#include "base/parallel.h"
#include "compress/polygon_compressor.h"

namespace btfx::bench {
using namespace compress;
using namespace format;
namespace {

struct Variant {
  const char* name;
  Method method;
  bool separateDc;
  bool project;
  bool subset; // only the first plainPolygons polygons
  bool refine = false;
  bool doubleSearch = false; // the power method in double (ChannelOptions::doubleSearch)
  bool weighted = false; // missing textures as missing entries instead of the paper's zeros
};

constexpr Variant kVariants[] = {
    {"svd", Method::Svd, false, false, false},   {"svd+dc", Method::Svd, true, false, false},
    {"tpe3", Method::Tpe3, true, true, false},   {"tpe3-plain", Method::Tpe3, true, false, true},
    {"tpe4", Method::Tpe4, true, true, false},   {"tpe4-plain", Method::Tpe4, true, false, true},
    {"tpe3-f64", Method::Tpe3, true, true, false, false, true},
    {"tpe4-f64", Method::Tpe4, true, true, false, false, true},
    {"tpe3+refine", Method::Tpe3, true, true, true, true},
    {"tpe4+refine", Method::Tpe4, true, true, true, true},
    {"tucker", Method::Tucker, true, false, false},
    {"tpe3+weighted", Method::Tpe3, true, true, false, false, false, true},
    {"tpe4+weighted", Method::Tpe4, true, true, false, false, false, true},
};

// The rows best-of chooses among, per channel tensor, the smallest that meets the stopping rule.
constexpr const char* kBestOfInputs[] = {"svd", "tpe3", "tpe4"};

// Whether others are made from the row's per-tensor results (best-of from these three, tpeN@M from tpeN).
bool isInput(const std::string& name) {
  return std::find(std::begin(kBestOfInputs), std::end(kBestOfInputs), name) != std::end(kBestOfInputs);
}

bool wanted(const BenchOptions& options, const std::string& name) {
  return options.methods.empty() || std::find(options.methods.begin(), options.methods.end(), name) != options.methods.end();
}

size_t variantCount(const BenchOptions& options, const Variant& v) {
  return v.subset ? std::min(options.plainPolygons, options.polygons) : options.polygons;
}

double bytesPerTermOf(Method method, const Grid& g) {
  double bytes = 0;
  for (size_t d : packedDims(method, g)) bytes += 2.0 * double(d);
  return bytes;
}

// The error ratios of one compressed tensor's stopping rule (zero where a norm is).
double residualToTargetOf(const ChannelStats& s) { return s.targetSquared > 0 ? s.residualSquared / s.targetSquared : 0.0; }
double approximationRateOf(const ChannelStats& s) { return s.dataSquared > 0 ? std::sqrt(s.residualSquared / s.dataSquared) : 0.0; }

// One channel tensor of a polygon compressed as `v` and measured. The captured-texture error needs a
// decode, so it is measured only when `measurePresent`.
TensorResult measureChannel(const PolygonTextures& p, size_t c, const Variant& v, const ChannelOptions& co, double bytesPerTerm,
                            bool measurePresent) {
  const Grid& g = p.grid;
  const double t0 = threadCpuSeconds();
  const ChannelResult r = compressChannel(g, p.channel(c), co, "bench", p.present);
  TensorResult u;
  u.seconds = threadCpuSeconds() - t0;
  const bool tucker = v.method == Method::Tucker;
  // Tucker's "terms" are its texel basis size r0, the engine's K; its bytes are core and bases.
  u.terms = tucker ? double(r.tucker.ranks[0]) : double(r.terms.terms());
  const double dcBytes = r.dc.q.empty() ? 0.0 : 2.0 * double(g.textures());
  const double factorBytes = tucker ? double(2 * r.tucker.core.size() + 2 * (r.tucker.q[0].size() + r.tucker.q[1].size() + r.tucker.q[2].size()))
                                    : u.terms * bytesPerTerm;
  const double scaleBytes = tucker ? double(tuckerBytes(r.tucker)) - factorBytes + 16 : u.terms * 4.0 * double(r.dims.size() + 1);
  u.bytes = factorBytes + dcBytes;
  u.fileBytes = factorBytes + scaleBytes + dcBytes + (dcBytes > 0 ? 4 : 0);
  for (size_t ph = 0; ph < kPhaseCount; ++ph) u.phaseSeconds[ph] = r.stats.phaseSeconds[ph];
  u.iterations = double(r.stats.powerIterations);
  u.nonConverged = r.stats.nonConverged;
  u.unmet = r.stats.metTarget ? 0 : 1;
  u.residualToTarget = residualToTargetOf(r.stats);
  u.approximationRate = approximationRateOf(r.stats);
  // Error on the captured textures only, the measure both missing-texture treatments share.
  if (measurePresent) {
    u.presentSquared = presentResidualSquared(g, p.channel(c), decodeChannel(g, r), p.present);
    u.presentSamples = double(std::count(p.present.begin(), p.present.end(), uint8_t(1))) * double(g.texels);
  }
  if (tucker)
    for (size_t m = 0; m < 3; ++m) u.tuckerRanks[m] = double(r.tucker.ranks[m]);
  return u;
}

// Colour as one more mode: one (texel, view, light, colour) tensor per polygon, DC per texture and
// colour, the rule summed over the three channels' textures. Reported per channel.
TensorResult measureColourTensor(const PolygonTextures& p, double bytesPerTerm, const StoppingRule& rule) {
  const Grid& g = p.grid;
  const size_t channels = p.channels;
  const double t0 = threadCpuSeconds();
  Tensor a = packColour(g, p.values, channels);
  ChannelOptions co = paperChannelOptions(Method::Tpe3);
  co.rule = rule;
  const ChannelResult r = compressPacked(std::move(a), g.textures() * channels, co);
  TensorResult u;
  u.seconds = threadCpuSeconds() - t0;
  u.channels = channels;
  u.terms = double(r.terms.terms());
  u.iterations = double(r.stats.powerIterations);
  u.nonConverged = r.stats.nonConverged;
  u.unmet = r.stats.metTarget ? 0 : 1;
  u.residualToTarget = residualToTargetOf(r.stats);
  u.approximationRate = approximationRateOf(r.stats);
  const double dcBytes = 2.0 * double(g.textures() * channels);
  u.bytes = u.terms * bytesPerTerm + dcBytes;
  u.fileBytes = u.terms * (bytesPerTerm + 4.0 * 5) + dcBytes + 4;
  return u;
}

// Luminance/chroma: RGB turned by an orthonormal transform into Y = (R+G+B)/sqrt3, C1 = (R-G)/sqrt2,
// C2 = (R+G-2B)/sqrt6, each compressed by tpe3 under the same per-channel rule. Orthonormal, so the RGB
// error is exactly the sum of the three channels' errors and the total bound equals the per-channel RGB
// rows'; it is re-measured in RGB from the decode. `channelTerms` gets the terms of Y, C1 and C2.
TensorResult measureLumChroma(const PolygonTextures& p, double bytesPerTerm, double channelTerms[3], const StoppingRule& rule) {
  const Grid& g = p.grid;
  ChannelOptions co = paperChannelOptions(Method::Tpe3);
  co.rule = rule;
  const size_t n = g.textures() * g.texels;
  const double t0 = threadCpuSeconds();
  std::vector<float> ycc(p.values.begin(), p.values.begin() + std::ptrdiff_t(3 * n));
  rgbToLumChroma(ycc, n);
  std::vector<ChannelResult> results;
  for (size_t c = 0; c < 3; ++c) results.push_back(compressChannel(g, std::span<const float>(ycc).subspan(c * n, n), co, "bench"));
  TensorResult u;
  u.seconds = threadCpuSeconds() - t0;
  u.channels = 3;
  // The RGB residual of the inverse transform of the decoded channels (not the transform's identity).
  std::vector<double> decoded(3 * n);
  for (size_t c = 0; c < 3; ++c) {
    const std::vector<double> channel = decodeChannel(g, results[c]);
    std::copy(channel.begin(), channel.end(), decoded.begin() + std::ptrdiff_t(c * n));
  }
  lumChromaToRgb(decoded, n);
  double residual = 0, target = 0, data = 0;
  for (size_t c = 0; c < 3; ++c) {
    for (size_t k = 0; k < n; ++k) {
      const double e = decoded[c * n + k] - double(p.values[c * n + k]);
      residual += e * e;
      data += double(p.values[c * n + k]) * double(p.values[c * n + k]);
    }
    target += results[c].stats.targetSquared;
  }
  const double dcBytes = 2.0 * double(g.textures());
  for (size_t c = 0; c < 3; ++c) {
    const ChannelResult& r = results[c];
    const double terms = double(r.terms.terms());
    channelTerms[c] = terms;
    u.terms += terms;
    u.iterations += double(r.stats.powerIterations);
    u.nonConverged += r.stats.nonConverged;
    u.unmet += r.stats.metTarget ? 0 : 1;
    u.bytes += terms * bytesPerTerm + dcBytes;
    u.fileBytes += terms * (bytesPerTerm + 16) + dcBytes + 4;
  }
  u.residualToTarget = target > 0 ? residual / target : 0.0; // RGB residual over the summed bound
  u.approximationRate = data > 0 ? std::sqrt(residual / data) : 0.0;
  return u;
}

// A unit's size and speed alone, what the rows made from other rows' results report.
TensorResult sizeAndSpeed(const TensorResult& u) {
  TensorResult s;
  s.channels = u.channels;
  s.terms = u.terms;
  s.seconds = u.seconds;
  s.bytes = u.bytes;
  return s;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

BenchRow summariseRow(const std::string& method, double bytesPerTerm, std::span<const TensorResult> units, TermsPer termsPer) {
  BenchRow row;
  row.method = method;
  row.bytesPerTerm = bytesPerTerm;
  double terms = 0, seconds = 0, iterations = 0, ratio = 0, rate = 0, bytes = 0, fileBytes = 0;
  double phases[kPhaseCount] = {}, presentSquared = 0, presentSamples = 0;
  for (const TensorResult& u : units) {
    row.tensors += u.channels;
    terms += u.terms;
    seconds += u.seconds;
    for (size_t ph = 0; ph < kPhaseCount; ++ph) phases[ph] += u.phaseSeconds[ph];
    iterations += u.iterations;
    row.nonConverged += u.nonConverged;
    row.unmet += u.unmet;
    ratio += u.residualToTarget;
    rate += u.approximationRate;
    bytes += u.bytes;
    fileBytes += u.fileBytes;
    presentSquared += u.presentSquared;
    presentSamples += u.presentSamples;
  }
  if (units.empty() || row.tensors == 0) return row;
  const double n = double(row.tensors), perUnit = double(units.size());
  row.averageTerms = terms / (termsPer == TermsPer::Unit ? perUnit : n);
  row.averageBytes = bytes / n;
  row.averageFileBytes = fileBytes / n;
  row.msPerTensor = 1000.0 * seconds / n;
  row.termsPerSecondPerCore = seconds > 0 ? terms / seconds : 0.0;
  row.iterationsPerTerm = terms > 0 ? iterations / terms : 0.0;
  row.residualToTarget = ratio / perUnit;
  row.approximationRate = rate / perUnit;
  for (size_t ph = 0; ph < kPhaseCount; ++ph) row.phaseMs[ph] = 1000.0 * phases[ph] / n;
  row.presentRmse = presentSamples > 0 ? std::sqrt(presentSquared / presentSamples) : 0.0;
  return row;
}

BenchRow medianRun(std::vector<BenchRow> runs) {
  if (runs.empty()) return {};
  const double presentRmse = runs.front().presentRmse;
  std::sort(runs.begin(), runs.end(),
            [](const BenchRow& x, const BenchRow& y) { return x.termsPerSecondPerCore < y.termsPerSecondPerCore; });
  BenchRow row = runs[runs.size() / 2];
  row.presentRmse = presentRmse;
  row.rateMin = runs.front().termsPerSecondPerCore;
  row.rateMax = runs.back().termsPerSecondPerCore;
  return row;
}

size_t table2Steps(const BenchOptions& options) {
  size_t total = 0;
  for (const Variant& v : kVariants)
    if (wanted(options, v.name)) total += variantCount(options, v);
  return total + (wanted(options, "tpe3+colour") ? options.polygons : 0) +
         (wanted(options, "tpe3+lumchroma") && options.data.channels == 3 ? options.polygons : 0);
}

std::vector<std::string> table2SkippedRows(const BenchOptions& options) {
  std::vector<std::string> lines;
  std::string lacking;
  size_t have = 0;
  for (const char* input : kBestOfInputs) {
    if (wanted(options, input)) ++have;
    else lacking += std::string(lacking.empty() ? "" : ", ") + input;
  }
  if (have > 0 && !lacking.empty())
    lines.push_back("best-of: left out: it needs svd, tpe3 and tpe4; the method list lacks " + lacking);
  if (std::min(options.plainPolygons, options.polygons) > 0)
    for (const char* projected : {"tpe3", "tpe4"}) {
      const std::string name = projected;
      if (!wanted(options, name) && (wanted(options, name + "-plain") || wanted(options, name + "+refine")))
        lines.push_back(name + "@N: left out: it needs " + name + ", which the method list lacks");
    }
  return lines;
}

// The benchmark's polygons: synthetic, or read from a raw database (one reader, shared under a lock).
class PolygonSource {
public:
  explicit PolygonSource(const BenchOptions& o) : data_(o.data) {
    if (o.database.empty()) return;
    db_.emplace(DatabaseReader::open(o.database).take());
    data_.grid = db_->info().grid;
    data_.channels = db_->info().channels;
  }
  PolygonTextures operator()(size_t i) {
    if (!db_) return syntheticPolygon(data_, i);
    std::lock_guard lock(mutex_);
    return db_->read(i).take();
  }
  const SyntheticBtfOptions& data() const { return data_; }
  size_t available() const { return db_ ? db_->info().polygonCount() : SIZE_MAX; }

private:
  SyntheticBtfOptions data_;
  std::optional<DatabaseReader> db_;
  std::mutex mutex_;
};

std::vector<BenchRow> runTable2(const BenchOptions& requested, const std::function<void(size_t, size_t)>& progress) {
  std::vector<BenchRow> rows;
  PolygonSource source(requested);
  BenchOptions options = requested;
  options.data = source.data();
  options.polygons = std::min(options.polygons, source.available());
  const Grid& g = options.data.grid;
  const size_t channels = options.data.channels;
  const size_t total = table2Steps(options);
  size_t done = 0;
  std::mutex mutex;
  const auto step = [&] {
    std::lock_guard lock(mutex);
    if (progress) progress(++done, total);
  };
  const size_t repeats = std::max<size_t>(options.repeats, 1);
  // The first run's per-tensor results of the rows others are made from (best-of, tpe3@N, tpe4@N).
  std::map<std::string, std::vector<TensorResult>> inputs;
  for (const Variant& v : kVariants) {
    const size_t count = variantCount(options, v);
    if (count == 0 || !wanted(options, v.name)) continue;
    ChannelOptions co = paperChannelOptions(v.method);
    co.rule = options.rule;
    co.separateDc = v.separateDc;
    co.project = v.project;
    co.refine = v.refine;
    co.doubleSearch = v.doubleSearch;
    co.missing = v.weighted ? MissingMode::Weighted : MissingMode::Dc;
    const double bytesPerTerm = bytesPerTermOf(v.method, g);
    std::vector<BenchRow> runs;
    std::vector<TensorResult> first;
    for (size_t rep = 0; rep < repeats; ++rep) {
      std::vector<TensorResult> units(count * channels);
      const auto start = std::chrono::steady_clock::now();
      parallelFor(count, options.threads, [&](size_t i) {
        const PolygonTextures p = source(i);
        for (size_t c = 0; c < channels; ++c) units[i * channels + c] = measureChannel(p, c, v, co, bytesPerTerm, rep == 0);
        if (rep == 0) step();
      });
      BenchRow row = summariseRow(v.name, bytesPerTerm, units);
      row.wallSeconds = secondsSince(start);
      if (v.method == Method::Tucker) {
        double ranks[3] = {};
        for (const TensorResult& u : units)
          for (size_t m = 0; m < 3; ++m) ranks[m] += u.tuckerRanks[m];
        const double n = double(row.tensors);
        char note[160];
        std::snprintf(note, sizeof note, "mean ranks %.1f x %.1f x %.1f (avg terms = r0, the engine's texel basis)",
                      ranks[0] / n, ranks[1] / n, ranks[2] / n);
        row.note = note;
      }
      runs.push_back(row);
      if (rep == 0) first = std::move(units);
    }
    rows.push_back(medianRun(std::move(runs)));
    if (isInput(v.name)) inputs[v.name] = std::move(first);
  }

  if (wanted(options, "tpe3+colour")) {
    const double bytesPerTerm = 2.0 * double(g.texels + g.views() + g.lights() + channels);
    std::vector<TensorResult> units(options.polygons);
    const auto start = std::chrono::steady_clock::now();
    parallelFor(options.polygons, options.threads, [&](size_t i) {
      units[i] = measureColourTensor(source(i), bytesPerTerm, options.rule);
      step();
    });
    // Per polygon: one tensor holds all channels.
    BenchRow row = summariseRow("tpe3+colour", bytesPerTerm / double(channels), units, TermsPer::Unit);
    row.wallSeconds = secondsSince(start);
    rows.push_back(row);
  }

  if (wanted(options, "tpe3+lumchroma") && channels == 3) {
    const double bytesPerTerm = bytesPerTermOf(Method::Tpe3, g);
    std::vector<TensorResult> units(options.polygons);
    std::vector<std::array<double, 3>> channelTerms(options.polygons);
    const auto start = std::chrono::steady_clock::now();
    parallelFor(options.polygons, options.threads, [&](size_t i) {
      units[i] = measureLumChroma(source(i), bytesPerTerm, channelTerms[i].data(), options.rule);
      step();
    });
    BenchRow row = summariseRow("tpe3+lumchroma", bytesPerTerm, units);
    row.wallSeconds = secondsSince(start);
    double terms[3] = {};
    for (const std::array<double, 3>& t : channelTerms)
      for (size_t c = 0; c < 3; ++c) terms[c] += t[c];
    const double polygons = double(options.polygons);
    row.note = "terms Y " + std::to_string(terms[0] / polygons).substr(0, 5) + ", C1 " +
               std::to_string(terms[1] / polygons).substr(0, 5) + ", C2 " + std::to_string(terms[2] / polygons).substr(0, 5);
    rows.push_back(row);
  }

  // The projected rows again over the polygons the plain and refine rows used, for a like comparison.
  const size_t subset = std::min(options.plainPolygons, options.polygons) * channels;
  for (const Method m : {Method::Tpe3, Method::Tpe4}) {
    const std::string name = m == Method::Tpe3 ? "tpe3" : "tpe4";
    const auto projected = inputs.find(name);
    if (subset == 0 || projected == inputs.end() || projected->second.size() < subset) continue;
    std::vector<TensorResult> units;
    for (size_t t = 0; t < subset; ++t) units.push_back(sizeAndSpeed(projected->second[t]));
    rows.push_back(summariseRow(name + "@" + std::to_string(subset / channels), bytesPerTermOf(m, g), units));
  }

  // Per channel tensor the smallest of svd, tpe3 and tpe4 that meets the stopping rule, at the cost of
  // running all three; only when all three ran over the same tensors.
  std::vector<const std::vector<TensorResult>*> choices;
  for (const char* name : kBestOfInputs) {
    const auto found = inputs.find(name);
    if (found == inputs.end() || found->second.empty() || (!choices.empty() && found->second.size() != choices[0]->size())) break;
    choices.push_back(&found->second);
  }
  if (choices.size() == std::size(kBestOfInputs)) {
    // The chosen method's whole result (terms, bytes, residual), the time of all three; where none meets
    // the rule, the smallest, its unmet count kept.
    std::vector<TensorResult> units(choices[0]->size());
    for (size_t t = 0; t < units.size(); ++t) {
      const TensorResult* best = &(*choices[0])[t];
      double seconds = 0, phaseSeconds[kPhaseCount] = {};
      for (const std::vector<TensorResult>* choice : choices) {
        const TensorResult& u = (*choice)[t];
        const bool better = (u.unmet == 0 && best->unmet != 0) || ((u.unmet == 0) == (best->unmet == 0) && u.bytes < best->bytes);
        if (better) best = &u;
        seconds += u.seconds;
        for (size_t ph = 0; ph < kPhaseCount; ++ph) phaseSeconds[ph] += u.phaseSeconds[ph];
      }
      units[t] = *best;
      units[t].seconds = seconds;
      for (size_t ph = 0; ph < kPhaseCount; ++ph) units[t].phaseSeconds[ph] = phaseSeconds[ph];
    }
    rows.push_back(summariseRow("best-of", 0, units));
  }
  return rows;
}

std::string formatTable2(const std::vector<BenchRow>& rows) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-14s %7s %9s %10s %9s %10s %9s %10s %7s %7s %6s %8s %8s %8s\n", "method",
                "tensors", "B/term", "avg terms", "avg B", "file B", "ms/tensor", "terms/s/c", "it/term", "noconv",
                "unmet", "R2/tgt", "|R|/|A|", "rmse(p)");
  out += line;
  double svdBytes = 0;
  for (const BenchRow& r : rows)
    if (r.method == "svd") svdBytes = r.averageBytes;
  for (const BenchRow& r : rows) {
    std::snprintf(line, sizeof line, "%-14s %7zu %9.0f %10.2f %9.0f %10.0f %9.2f %10.0f %7.1f %7zu %6zu %8.3f %8.4f %8.3f\n",
                  r.method.c_str(), r.tensors, r.bytesPerTerm, r.averageTerms, r.averageBytes, r.averageFileBytes,
                  r.msPerTensor, r.termsPerSecondPerCore, r.iterationsPerTerm, r.nonConverged, r.unmet,
                  r.residualToTarget, r.approximationRate, r.presentRmse);
    out += line;
  }
  for (const BenchRow& r : rows)
    if (!r.note.empty()) out += r.method + ": " + r.note + "\n";
  for (const BenchRow& r : rows) {
    if (r.rateMax <= 0 && r.phaseMs[PhaseExpand] <= 0) continue;
    std::snprintf(line, sizeof line, "%-14s terms/s/core median %.0f (min %.0f, max %.0f); CPU ms/tensor:", r.method.c_str(),
                  r.termsPerSecondPerCore, r.rateMin, r.rateMax);
    out += line;
    for (size_t ph = 0; ph < kPhaseCount; ++ph) {
      std::snprintf(line, sizeof line, " %s %.2f", kPhaseNames[ph], r.phaseMs[ph]);
      out += line;
    }
    out += "\n";
  }
  if (svdBytes > 0) {
    out += "size ratio to svd (paper: 3D TPE 2.44x smaller, 4D TPE 2.22x):";
    for (const BenchRow& r : rows) {
      std::snprintf(line, sizeof line, " %s %.2fx", r.method.c_str(), svdBytes / r.averageBytes);
      out += line;
    }
    out += "\n";
  }
  return out;
}

std::string formatTable2Csv(const std::vector<BenchRow>& rows) {
  std::string out = "method,tensors,bytes_per_term,average_terms,average_bytes,average_file_bytes,ms_per_tensor,"
                    "terms_per_second_per_core,iterations_per_term,non_converged,unmet,residual_to_target,"
                    "approximation_rate,wall_seconds,present_rmse\n";
  char line[512];
  for (const BenchRow& r : rows) {
    std::snprintf(line, sizeof line, "%s,%zu,%.0f,%.4f,%.1f,%.1f,%.4f,%.1f,%.3f,%zu,%zu,%.5f,%.6f,%.3f,%.4f\n",
                  r.method.c_str(), r.tensors, r.bytesPerTerm, r.averageTerms, r.averageBytes, r.averageFileBytes,
                  r.msPerTensor, r.termsPerSecondPerCore, r.iterationsPerTerm, r.nonConverged, r.unmet,
                  r.residualToTarget, r.approximationRate, r.wallSeconds, r.presentRmse);
    out += line;
  }
  return out;
}

} // namespace btfx::bench
