#pragma once
// The paper's Table 2 experiment (section 4) as a benchmark, on synthetic_btf.h data: for each method,
// data size per term, average terms, average bytes per polygon (per colour channel, as the paper's
// sizes are), compression time, power iterations and the non-converged count. Not a test: it times.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "bench/synthetic_btf.h"

namespace btfx::bench {

struct BenchOptions {
  size_t polygons = 100;     // the paper used 100
  size_t plainPolygons = 10; // unprojected TPE runs (slow) on the first this many, to compare
  size_t threads = 0;        // polygons in parallel; 0 = all cores
  SyntheticBtfOptions data;
  // Row names to run (formatTable2 lists them); empty = all. The best-of and @N rows need svd, tpe3, tpe4.
  std::vector<std::string> methods;
  // Runs of each row; terms/s/core is the median run's (a shared machine is noisy), with min and max.
  size_t repeats = 1;
  // A raw database to benchmark instead of the synthetic BTF (its first `polygons` polygons; the
  // database's grid and channels replace data's).
  std::string database;
};

struct BenchRow {
  std::string method;          // svd, svd+dc, tpe3, tpe3-plain, tpe4, tpe4-plain, ... (see formatTable2)
  size_t tensors = 0;          // channel tensors compressed
  double bytesPerTerm = 0;     // 2 bytes per factor element (paper's accounting)
  double averageTerms = 0;     // per channel tensor (tpe3+colour: per polygon, all channels in one)
  double averageBytes = 0;     // terms * bytesPerTerm + DC (2 bytes per texture when separated)
  double averageFileBytes = 0; // as stored: plus float scales and coefficients per term
  double msPerTensor = 0;      // CPU time to compress one channel tensor (one core, thread CPU clock)
  double termsPerSecondPerCore = 0; // terms / CPU seconds
  double iterationsPerTerm = 0;
  size_t nonConverged = 0;
  size_t unmet = 0;              // tensors that hit maxTerms before the stopping rule
  double residualToTarget = 0;   // mean ||R||^2 / target after quantisation (<= 1 when met)
  double approximationRate = 0;  // mean ||R|| / ||A|| (the paper's "about 0.01")
  double wallSeconds = 0;        // whole row, all threads
  double rateMin = 0, rateMax = 0; // terms/s/core over the repeats (median in termsPerSecondPerCore)
  double phaseMs[5] = {};          // CPU ms per tensor in each compressPacked phase (kPhaseNames)
  double presentRmse = 0;          // RMSE over the captured textures' samples (both missing treatments)
  std::string note;                // a row's own detail (e.g. lum/chroma terms per channel)
};

// Runs every method over the same polygons. `progress(done, total)` may be empty.
std::vector<BenchRow> runTable2(const BenchOptions& options,
                                const std::function<void(size_t, size_t)>& progress = {});

// The number of progress steps runTable2 reports (polygon runs over all methods).
size_t table2Steps(const BenchOptions& options);

std::string formatTable2(const std::vector<BenchRow>& rows);
std::string formatTable2Csv(const std::vector<BenchRow>& rows);

} // namespace btfx::bench
