#include "bench/table2_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <mutex>
#include <optional>

#include "format/btf_database.h"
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
  bool weighted = false; // missing textures as missing entries (item 6b) instead of the paper's zeros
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

bool wanted(const BenchOptions& options, const std::string& name) {
  return options.methods.empty() || std::find(options.methods.begin(), options.methods.end(), name) != options.methods.end();
}

size_t variantCount(const BenchOptions& options, const Variant& v) {
  return v.subset ? std::min(options.plainPolygons, options.polygons) : options.polygons;
}

} // namespace

size_t table2Steps(const BenchOptions& options) {
  size_t total = 0;
  for (const Variant& v : kVariants)
    if (wanted(options, v.name)) total += v.subset ? std::min(options.plainPolygons, options.polygons) : options.polygons;
  return total + (wanted(options, "tpe3+colour") ? options.polygons : 0) +
         (wanted(options, "tpe3+lumchroma") && options.data.channels == 3 ? options.polygons : 0);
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
  const size_t total = table2Steps(options);
  size_t done = 0;
  std::mutex mutex;
  const size_t repeats = std::max<size_t>(options.repeats, 1);
  // Per-tensor bytes and seconds of svd, tpe3 and tpe4, for the per-tensor best choice (item 6d).
  std::vector<std::vector<double>> choiceBytes(3), choiceSeconds(3), choiceTerms(3);
  for (const Variant& v : kVariants) {
    const size_t count = variantCount(options, v);
    if (count == 0 || !wanted(options, v.name)) continue;
    ChannelOptions co = paperChannelOptions(v.method);
    co.separateDc = v.separateDc;
    co.project = v.project;
    co.refine = v.refine;
    co.doubleSearch = v.doubleSearch;
    co.missing = v.weighted ? MissingMode::Weighted : MissingMode::Dc;
    const int choice = v.method == Method::Tucker || v.weighted || v.doubleSearch || v.subset || v.separateDc != (v.method != Method::Svd) ? -1 : int(v.method);
    if (choice >= 0) {
      choiceBytes[size_t(choice)].assign(count * options.data.channels, 0.0);
      choiceSeconds[size_t(choice)].assign(count * options.data.channels, 0.0);
      choiceTerms[size_t(choice)].assign(count * options.data.channels, 0.0);
    }
    double bytesPerTerm = 0;
    for (size_t d : packedDims(v.method, g)) bytesPerTerm += 2.0 * double(d);
    std::vector<BenchRow> runs;
    for (size_t rep = 0; rep < repeats; ++rep) {
      BenchRow row;
      row.method = v.name;
      row.bytesPerTerm = bytesPerTerm;
      double terms = 0, seconds = 0, iterations = 0, ratio = 0, rate = 0, fileBytes = 0, bytes = 0;
      double phases[kPhaseCount] = {}, presentSquared = 0, presentSamples = 0, coreSum[3] = {};
      const auto start = std::chrono::steady_clock::now();
      parallelFor(count, options.threads, [&](size_t i) {
        const PolygonTextures p = source(i);
        for (size_t c = 0; c < p.channels; ++c) {
          const double t0 = threadCpuSeconds();
          const ChannelResult r = compressChannel(p.grid, p.channel(c), co, "bench", p.present);
          const double s = threadCpuSeconds() - t0;
          const bool tucker = v.method == Method::Tucker;
          // Tucker's "terms" are its texel basis size r0, the engine's K; its bytes are core and bases.
          const double k = tucker ? double(r.tucker.ranks[0]) : double(r.terms.terms());
          const double dcBytes = r.dc.q.empty() ? 0.0 : 2.0 * double(g.textures());
          const double factorBytes = tucker ? double(2 * r.tucker.core.size() + 2 * (r.tucker.q[0].size() + r.tucker.q[1].size() + r.tucker.q[2].size()))
                                            : k * bytesPerTerm;
          const double scaleBytes = tucker ? double(tuckerBytes(r.tucker)) - factorBytes + 16 : k * 4.0 * double(r.dims.size() + 1);
          // Error on the captured textures only, the measure both missing-texture treatments share.
          const double present = rep == 0 ? presentResidualSquared(g, p.channel(c), decodeChannel(g, r), p.present) : 0.0;
          const double captured = double(std::count(p.present.begin(), p.present.end(), uint8_t(1)));
          std::lock_guard lock(mutex);
          presentSquared += present;
          presentSamples += captured * double(g.texels);
          ++row.tensors;
          terms += k;
          seconds += s;
          for (size_t ph = 0; ph < kPhaseCount; ++ph) phases[ph] += r.stats.phaseSeconds[ph];
          iterations += double(r.stats.powerIterations);
          row.nonConverged += r.stats.nonConverged;
          row.unmet += r.stats.metTarget ? 0 : 1;
          ratio += r.stats.targetSquared > 0 ? r.stats.residualSquared / r.stats.targetSquared : 0.0;
          rate += r.stats.dataSquared > 0 ? std::sqrt(r.stats.residualSquared / r.stats.dataSquared) : 0.0;
          bytes += factorBytes + dcBytes;
          if (tucker) {
            coreSum[0] += double(r.tucker.ranks[0]);
            coreSum[1] += double(r.tucker.ranks[1]);
            coreSum[2] += double(r.tucker.ranks[2]);
          }
          if (choice >= 0 && rep == 0) {
            choiceBytes[size_t(choice)][i * p.channels + c] = r.stats.metTarget ? k * bytesPerTerm + dcBytes : 1e300;
            choiceSeconds[size_t(choice)][i * p.channels + c] = s;
            choiceTerms[size_t(choice)][i * p.channels + c] = k;
          }
          fileBytes += factorBytes + scaleBytes + dcBytes + (dcBytes > 0 ? 4 : 0);
        }
        std::lock_guard lock(mutex);
        if (progress && rep == 0) progress(++done, total);
      });
      row.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double n = double(row.tensors);
      row.averageTerms = terms / n;
      row.averageBytes = bytes / n;
      row.averageFileBytes = fileBytes / n;
      row.msPerTensor = 1000.0 * seconds / n;
      row.termsPerSecondPerCore = seconds > 0 ? terms / seconds : 0.0;
      row.iterationsPerTerm = terms > 0 ? iterations / terms : 0.0;
      row.residualToTarget = ratio / n;
      row.approximationRate = rate / n;
      for (size_t ph = 0; ph < kPhaseCount; ++ph) row.phaseMs[ph] = 1000.0 * phases[ph] / n;
      row.presentRmse = presentSamples > 0 ? std::sqrt(presentSquared / presentSamples) : 0.0;
      if (v.method == Method::Tucker) {
        char note[160];
        std::snprintf(note, sizeof note, "mean ranks %.1f x %.1f x %.1f (avg terms = r0, the engine's texel basis)",
                      coreSum[0] / n, coreSum[1] / n, coreSum[2] / n);
        row.note = note;
      }
      runs.push_back(row);
    }
    // The median run by speed (results are identical between runs; only the timing differs).
    std::sort(runs.begin(), runs.end(),
              [](const BenchRow& x, const BenchRow& y) { return x.termsPerSecondPerCore < y.termsPerSecondPerCore; });
    BenchRow row = runs[runs.size() / 2];
    row.presentRmse = runs.front().presentRmse; // measured on the first run only (all runs decode the same)
    for (const BenchRow& run : runs)
      if (run.presentRmse > 0) row.presentRmse = run.presentRmse;
    row.rateMin = runs.front().termsPerSecondPerCore;
    row.rateMax = runs.back().termsPerSecondPerCore;
    rows.push_back(row);
  }
  // Colour as one more mode (issue 5 item 1 option): one (texel, view, light, colour) tensor per polygon,
  // DC per texture and colour, the rule summed over the three channels' textures. Reported per channel.
  if (wanted(options, "tpe3+colour")) {
    BenchRow row;
    row.method = "tpe3+colour";
    const double bytesPerTerm = 2.0 * double(g.texels + g.views() + g.lights() + options.data.channels);
    row.bytesPerTerm = bytesPerTerm / double(options.data.channels);
    double terms = 0, seconds = 0, iterations = 0, bytes = 0, fileBytes = 0, ratio = 0, rate = 0;
    const auto start = std::chrono::steady_clock::now();
    const size_t channels = options.data.channels;
    parallelFor(options.polygons, options.threads, [&](size_t i) {
      const PolygonTextures p = source(i);
      const double t0 = threadCpuSeconds();
      Tensor a({g.texels, g.views(), g.lights(), channels});
      for (size_t c = 0; c < channels; ++c)
        for (size_t t = 0; t < g.textures(); ++t)
          for (size_t x = 0; x < g.texels; ++x)
            a.data[(x * g.textures() + t) * channels + c] = double(p.values[(c * g.textures() + t) * g.texels + x]);
      const ChannelResult r = compressPacked(std::move(a), g.textures() * channels, paperChannelOptions(Method::Tpe3));
      const double s = threadCpuSeconds() - t0;
      std::lock_guard lock(mutex);
      row.tensors += channels;
      terms += double(r.terms.terms());
      seconds += s;
      iterations += double(r.stats.powerIterations);
      row.nonConverged += r.stats.nonConverged;
      row.unmet += r.stats.metTarget ? 0 : 1;
      ratio += r.stats.residualSquared / r.stats.targetSquared;
      rate += std::sqrt(r.stats.residualSquared / r.stats.dataSquared);
      const double dcBytes = 2.0 * double(g.textures() * channels);
      bytes += double(r.terms.terms()) * bytesPerTerm + dcBytes;
      fileBytes += double(r.terms.terms()) * (bytesPerTerm + 4.0 * 5) + dcBytes + 4;
      if (progress) progress(++done, total);
    });
    const double polygons = double(options.polygons), n = double(row.tensors);
    row.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.averageTerms = terms / polygons; // per polygon: one tensor holds all channels
    row.averageBytes = bytes / n;
    row.averageFileBytes = fileBytes / n;
    row.msPerTensor = 1000.0 * seconds / n;
    row.termsPerSecondPerCore = seconds > 0 ? terms / seconds : 0.0;
    row.iterationsPerTerm = terms > 0 ? iterations / terms : 0.0;
    row.residualToTarget = ratio / polygons;
    row.approximationRate = rate / polygons;
    rows.push_back(row);
  }

  // Luminance/chroma (issue 5 item 1 option): RGB turned by an orthonormal transform into
  // Y = (R+G+B)/sqrt3, C1 = (R-G)/sqrt2, C2 = (R+G-2B)/sqrt6, each compressed by tpe3 under the same
  // per-channel rule. Orthonormal, so the RGB error is exactly the sum of the three channels' errors and
  // the total bound equals the per-channel RGB rows'; it is re-measured in RGB from the decode.
  if (wanted(options, "tpe3+lumchroma") && options.data.channels == 3) {
    BenchRow row;
    row.method = "tpe3+lumchroma";
    double bytesPerTerm = 0;
    for (size_t d : packedDims(Method::Tpe3, g)) bytesPerTerm += 2.0 * double(d);
    row.bytesPerTerm = bytesPerTerm;
    double terms = 0, seconds = 0, iterations = 0, bytes = 0, fileBytes = 0, ratio = 0, rate = 0;
    double channelTerms[3] = {};
    const auto start = std::chrono::steady_clock::now();
    const ChannelOptions co = paperChannelOptions(Method::Tpe3);
    parallelFor(options.polygons, options.threads, [&](size_t i) {
      const PolygonTextures p = source(i);
      const size_t n = g.textures() * g.texels;
      const double t0 = threadCpuSeconds();
      std::vector<float> ycc(p.values.begin(), p.values.begin() + std::ptrdiff_t(3 * n));
      rgbToLumChroma(ycc, n);
      std::vector<ChannelResult> results;
      for (size_t c = 0; c < 3; ++c)
        results.push_back(compressChannel(g, std::span<const float>(ycc).subspan(c * n, n), co, "bench"));
      const double s = threadCpuSeconds() - t0;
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
      std::lock_guard lock(mutex);
      row.tensors += 3;
      seconds += s;
      for (size_t c = 0; c < 3; ++c) {
        const ChannelResult& r = results[c];
        terms += double(r.terms.terms());
        channelTerms[c] += double(r.terms.terms());
        iterations += double(r.stats.powerIterations);
        row.nonConverged += r.stats.nonConverged;
        row.unmet += r.stats.metTarget ? 0 : 1;
        const double dcBytes = 2.0 * double(g.textures());
        bytes += double(r.terms.terms()) * bytesPerTerm + dcBytes;
        fileBytes += double(r.terms.terms()) * (bytesPerTerm + 16) + dcBytes + 4;
      }
      ratio += residual / target;
      rate += std::sqrt(residual / data);
      if (progress) progress(++done, total);
    });
    const double n = double(row.tensors), polygons = double(options.polygons);
    row.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.averageTerms = terms / n;
    row.averageBytes = bytes / n;
    row.averageFileBytes = fileBytes / n;
    row.msPerTensor = 1000.0 * seconds / n;
    row.termsPerSecondPerCore = seconds > 0 ? terms / seconds : 0.0;
    row.iterationsPerTerm = terms > 0 ? iterations / terms : 0.0;
    row.residualToTarget = ratio / polygons; // RGB residual over the summed bound
    row.approximationRate = rate / polygons;
    row.note = "terms Y " + std::to_string(channelTerms[0] / polygons).substr(0, 5) + ", C1 " +
               std::to_string(channelTerms[1] / polygons).substr(0, 5) + ", C2 " +
               std::to_string(channelTerms[2] / polygons).substr(0, 5);
    rows.push_back(row);
  }

  // The projected rows again over the polygons the plain and refine rows used, for a like comparison.
  const size_t subset = std::min(options.plainPolygons, options.polygons) * options.data.channels;
  for (size_t m : {1u, 2u}) {
    if (subset == 0 || choiceTerms[m].size() < subset) continue;
    BenchRow r;
    r.method = std::string(m == 1 ? "tpe3" : "tpe4") + "@" + std::to_string(subset / options.data.channels);
    r.tensors = subset;
    for (size_t d : packedDims(m == 1 ? Method::Tpe3 : Method::Tpe4, g)) r.bytesPerTerm += 2.0 * double(d);
    double terms = 0, seconds = 0, bytes = 0;
    for (size_t t = 0; t < subset; ++t) {
      terms += choiceTerms[m][t];
      seconds += choiceSeconds[m][t];
      bytes += choiceBytes[m][t];
    }
    r.averageTerms = terms / double(subset);
    r.averageBytes = bytes / double(subset);
    r.msPerTensor = 1000 * seconds / double(subset);
    r.termsPerSecondPerCore = seconds > 0 ? terms / seconds : 0;
    rows.push_back(r);
  }
  BenchRow best;
  best.method = "best-of";
  const size_t n = choiceBytes[0].size();
  double bytes = 0, seconds = 0;
  for (size_t t = 0; t < n; ++t) {
    double b = choiceBytes[0][t];
    for (size_t m = 1; m < 3; ++m) b = std::min(b, choiceBytes[m][t]);
    bytes += b;
    seconds += choiceSeconds[0][t] + choiceSeconds[1][t] + choiceSeconds[2][t];
  }
  if (n > 0 && choiceBytes[1].size() == n && choiceBytes[2].size() == n) {
    best.tensors = n;
    best.averageBytes = bytes / double(n);
    best.msPerTensor = 1000 * seconds / double(n);
    rows.push_back(best);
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
