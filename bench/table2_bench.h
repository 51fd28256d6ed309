#pragma once
// The paper's Table 2 experiment (section 4) as a benchmark, on synthetic_btf.h data: for each method,
// data size per term, average terms, average bytes per polygon (per colour channel, as the paper's
// sizes are), compression time, power iterations and the non-converged count. Not a test: it times.
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "bench/synthetic_btf.h"
#include "compress/channel_compressor.h"

namespace btfx::bench {

struct BenchOptions {
  size_t polygons = 100;     // the paper used 100
  size_t plainPolygons = 10; // unprojected TPE runs (slow) on the first this many, to compare
  size_t threads = 0;        // polygons in parallel; 0 = all cores
  SyntheticBtfOptions data;
  // Row names to run (formatTable2 lists them); empty = all. Two kinds of row are made from other rows'
  // results rather than run: best-of needs svd, tpe3 and tpe4; tpe3@N needs tpe3, tpe4@N tpe4.
  std::vector<std::string> methods;
  // Runs of each row; terms/s/core is the median run's (a shared machine is noisy), with min and max.
  size_t repeats = 1;
  // A raw database to benchmark instead of the synthetic BTF (its first `polygons` polygons; the
  // database's grid and channels replace data's).
  std::string database;
  // Every row's stopping rule (the paper's by default: RSS 15 per texture).
  compress::StoppingRule rule = compress::paperStoppingRule();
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

// Runs every method over the same polygons. `progress(done, total)` may be empty. A row made from other
// rows' results is left out when the method list lacks one of its inputs (table2SkippedRows says which).
std::vector<BenchRow> runTable2(const BenchOptions& options,
                                const std::function<void(size_t, size_t)>& progress = {});

// The number of progress steps runTable2 reports (polygon runs over all methods).
size_t table2Steps(const BenchOptions& options);

// One line for each row made from others that runTable2 leaves out though the method list has rows it
// goes with: best-of when the list has some of svd, tpe3 and tpe4 but not all ("best-of: left out: it
// needs svd, tpe3 and tpe4; the method list lacks tpe3, tpe4"), tpeN@M when it has tpeN-plain or
// tpeN+refine but not tpeN.
std::vector<std::string> table2SkippedRows(const BenchOptions& options);

// Table 2's row statistics. Every row is summed from units of work measured one by one: a channel tensor
// (most rows), a polygon's one tensor of all channels (tpe3+colour) or a polygon's three lum/chroma
// channels (tpe3+lumchroma); the rows made from others' results keep their inputs' size and speed only.
struct TensorResult {
  size_t channels = 1;    // channel tensors the unit covers
  double terms = 0;       // Tucker: its texel basis size r0, the engine's K
  double seconds = 0;     // CPU seconds to compress the unit
  double phaseSeconds[compress::kPhaseCount] = {};
  double iterations = 0;  // power iterations
  size_t nonConverged = 0;
  size_t unmet = 0;       // channel tensors that hit maxTerms before the stopping rule
  double residualToTarget = 0;  // ||R||^2 / target, once per unit
  double approximationRate = 0; // ||R|| / ||A||, once per unit
  double bytes = 0;       // paper's accounting (2 bytes per factor element, plus DC)
  double fileBytes = 0;   // as stored
  double presentSquared = 0, presentSamples = 0; // squared error and samples over the captured textures
  double tuckerRanks[3] = {};                    // Tucker's core ranks (zero for the expansions)
};

// What averageTerms is counted per: each channel tensor, or each unit (tpe3+colour's polygon tensor).
enum class TermsPer { ChannelTensor, Unit };

// The one place a row's statistics are computed: sizes, times and phases per channel tensor, the error
// ratios per unit, terms/s/core and iterations/term over the sums, the captured-texture RMSE over all
// samples. Timings of the whole row (wallSeconds), repeats and notes are the caller's.
BenchRow summariseRow(const std::string& method, double bytesPerTerm, std::span<const TensorResult> units,
                      TermsPer termsPer = TermsPer::ChannelTensor);

// Repeated runs of one row as one: the median run by speed with the range of speeds (results are the same
// in every run; only the timing differs). runs[0] is the first run, the only one whose captured-texture
// error was measured.
BenchRow medianRun(std::vector<BenchRow> runs);

std::string formatTable2(const std::vector<BenchRow>& rows);
std::string formatTable2Csv(const std::vector<BenchRow>& rows);

} // namespace btfx::bench
