#include "compress/table2_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <time.h>

#include "compress/parallel.h"
#include "compress/polygon_compressor.h"

namespace btfx::compress {
namespace {

struct Variant {
  const char* name;
  Method method;
  bool separateDc;
  bool project;
  bool subset; // only the first plainPolygons polygons
  bool refine = false;
  bool single = false;
};

constexpr Variant kVariants[] = {
    {"svd", Method::Svd, false, false, false},   {"svd+dc", Method::Svd, true, false, false},
    {"tpe3", Method::Tpe3, true, true, false},   {"tpe3-plain", Method::Tpe3, true, false, true},
    {"tpe4", Method::Tpe4, true, true, false},   {"tpe4-plain", Method::Tpe4, true, false, true},
    {"tpe3-f32", Method::Tpe3, true, true, false, false, true},
    {"tpe4-f32", Method::Tpe4, true, true, false, false, true},
    {"tpe3+refine", Method::Tpe3, true, true, true, true},
    {"tpe4+refine", Method::Tpe4, true, true, true, true},
};

// CPU time of the calling thread: on a shared machine, wall time per tensor counts other jobs too.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

} // namespace

size_t table2Steps(const BenchOptions& options) {
  size_t total = 0;
  for (const Variant& v : kVariants) total += v.subset ? std::min(options.plainPolygons, options.polygons) : options.polygons;
  return total + options.polygons; // and the colour-as-a-mode row
}

std::vector<BenchRow> runTable2(const BenchOptions& options, const std::function<void(size_t, size_t)>& progress) {
  std::vector<BenchRow> rows;
  const Grid& g = options.data.grid;
  const size_t total = table2Steps(options);
  size_t done = 0;
  std::mutex mutex;
  // Per-tensor bytes and seconds of svd, tpe3 and tpe4, for the per-tensor best choice (item 6d).
  std::vector<std::vector<double>> choiceBytes(3), choiceSeconds(3), choiceTerms(3);
  for (const Variant& v : kVariants) {
    const size_t count = v.subset ? std::min(options.plainPolygons, options.polygons) : options.polygons;
    if (count == 0) continue;
    ChannelOptions co = paperChannelOptions(v.method);
    co.separateDc = v.separateDc;
    co.project = v.project;
    co.refine = v.refine;
    co.singleSearch = v.single;
    const int choice = v.single || v.subset || v.separateDc != (v.method != Method::Svd) ? -1 : int(v.method);
    if (choice >= 0) {
      choiceBytes[size_t(choice)].assign(count * options.data.channels, 0.0);
      choiceSeconds[size_t(choice)].assign(count * options.data.channels, 0.0);
      choiceTerms[size_t(choice)].assign(count * options.data.channels, 0.0);
    }
    BenchRow row;
    row.method = v.name;
    double bytesPerTerm = 0;
    for (size_t d : packedDims(v.method, g)) bytesPerTerm += 2.0 * double(d);
    row.bytesPerTerm = bytesPerTerm;
    double terms = 0, seconds = 0, iterations = 0, ratio = 0, rate = 0, fileBytes = 0, bytes = 0;
    const auto start = std::chrono::steady_clock::now();
    parallelFor(count, options.threads, [&](size_t i) {
      const PolygonTextures p = syntheticPolygon(options.data, i);
      for (size_t c = 0; c < p.channels; ++c) {
        const double t0 = threadCpuSeconds();
        const ChannelResult r = compressChannel(p.grid, p.channel(c), co, "bench");
        const double s = threadCpuSeconds() - t0;
        const double k = double(r.terms.terms());
        const double dcBytes = r.dc.q.empty() ? 0.0 : 2.0 * double(g.textures());
        std::lock_guard lock(mutex);
        ++row.tensors;
        terms += k;
        seconds += s;
        iterations += double(r.stats.powerIterations);
        row.nonConverged += r.stats.nonConverged;
        row.unmet += r.stats.metTarget ? 0 : 1;
        ratio += r.stats.targetSquared > 0 ? r.stats.residualSquared / r.stats.targetSquared : 0.0;
        rate += r.stats.dataSquared > 0 ? std::sqrt(r.stats.residualSquared / r.stats.dataSquared) : 0.0;
        bytes += k * bytesPerTerm + dcBytes;
        if (choice >= 0) {
          choiceBytes[size_t(choice)][i * p.channels + c] = r.stats.metTarget ? k * bytesPerTerm + dcBytes : 1e300;
          choiceSeconds[size_t(choice)][i * p.channels + c] = s;
          choiceTerms[size_t(choice)][i * p.channels + c] = k;
        }
        fileBytes += k * (bytesPerTerm + 4.0 * double(r.dims.size() + 1)) + dcBytes + (dcBytes > 0 ? 4 : 0);
      }
      std::lock_guard lock(mutex);
      if (progress) progress(++done, total);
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
    rows.push_back(row);
  }
  // Colour as one more mode (issue 5 item 1 option): one (texel, view, light, colour) tensor per polygon,
  // DC per texture and colour, the rule summed over the three channels' textures. Reported per channel.
  {
    BenchRow row;
    row.method = "tpe3+colour";
    const double bytesPerTerm = 2.0 * double(g.texels + g.views() + g.lights() + options.data.channels);
    row.bytesPerTerm = bytesPerTerm / double(options.data.channels);
    double terms = 0, seconds = 0, iterations = 0, bytes = 0, fileBytes = 0, ratio = 0, rate = 0;
    const auto start = std::chrono::steady_clock::now();
    const size_t channels = options.data.channels;
    parallelFor(options.polygons, options.threads, [&](size_t i) {
      const PolygonTextures p = syntheticPolygon(options.data, i);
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
  if (n > 0) {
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
  std::snprintf(line, sizeof line, "%-11s %7s %9s %10s %9s %10s %9s %10s %7s %7s %6s %8s %8s\n", "method",
                "tensors", "B/term", "avg terms", "avg B", "file B", "ms/tensor", "terms/s/c", "it/term", "noconv",
                "unmet", "R2/tgt", "|R|/|A|");
  out += line;
  const double svdBytes = rows.empty() ? 0 : rows[0].averageBytes;
  for (const BenchRow& r : rows) {
    std::snprintf(line, sizeof line, "%-11s %7zu %9.0f %10.2f %9.0f %10.0f %9.2f %10.0f %7.1f %7zu %6zu %8.3f %8.4f\n",
                  r.method.c_str(), r.tensors, r.bytesPerTerm, r.averageTerms, r.averageBytes, r.averageFileBytes,
                  r.msPerTensor, r.termsPerSecondPerCore, r.iterationsPerTerm, r.nonConverged, r.unmet,
                  r.residualToTarget, r.approximationRate);
    out += line;
  }
  if (!rows.empty()) {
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
                    "approximation_rate,wall_seconds\n";
  char line[512];
  for (const BenchRow& r : rows) {
    std::snprintf(line, sizeof line, "%s,%zu,%.0f,%.4f,%.1f,%.1f,%.4f,%.1f,%.3f,%zu,%zu,%.5f,%.6f,%.3f\n",
                  r.method.c_str(), r.tensors, r.bytesPerTerm, r.averageTerms, r.averageBytes, r.averageFileBytes,
                  r.msPerTensor, r.termsPerSecondPerCore, r.iterationsPerTerm, r.nonConverged, r.unmet,
                  r.residualToTarget, r.approximationRate, r.wallSeconds);
    out += line;
  }
  return out;
}

} // namespace btfx::compress
