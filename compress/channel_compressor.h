#pragma once
// Compression of one polygon's texture set for one colour channel: packing, DC separation, expansion by
// the chosen method, 16-bit quantisation, and a check of the stopping rule on what the file will hold.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "base/error.h"
#include "compress/packing.h"
#include "compress/power_method.h"
#include "compress/quantize.h"
#include "compress/stopping_rule.h"
#include "compress/tucker.h"

namespace btfx::compress {

// How missing textures (occluded lamps, invisible views) enter the fit.
enum class MissingMode : uint32_t {
  Dc,       // the paper: their samples are 0 and count like captured ones
  Weighted, // missing entries: weight 0 in the fit, filled by EM imputation (missing.h)
};

struct ChannelOptions {
  Method method = Method::Tpe3;
  MissingMode missing = MissingMode::Dc;
  size_t emRounds = 3; // Weighted: fit-and-refill rounds
  StoppingRule rule = paperStoppingRule();
  // DC separation (paper section 4) for TPE; the paper's SVD figures (Table 2) have none.
  bool separateDc = true;
  // Beyond the paper (factored_dc.h): the separated DC stored as its fewest leading singular terms whose
  // error stays within `dcShare` of the rule's target, where that is smaller than 2 bytes per texture.
  // Methods whose packed tensor has a view mode (tpe3, tpe4, tucker); svd keeps a dense DC.
  // A hundredth is smallest of 0.001 to 1 on the default-rig post box (60 polygons, tpe3 at the rule:
  // 8.3% smaller than dense; 0.1 gave 7.8%, 1.0 4.2%): a term the DC leaves costs the AC part more.
  bool factorDc = false;
  double dcShare = 0.01;
  // Beyond the paper: store the factor codes at the fewest bits of format::kCodeBits (8, 10, 12) with
  // which the quantised expansion still meets the rule, checked on the residual like 16 bits; 16 where
  // none does. svd, tpe3 and tpe4 (tucker's factors stay 16-bit).
  bool fewerBits = false;
  // Expand in the leading subspaces of each mode (subspace.h) instead of the full tensor.
  bool project = true;
  // Share of the target energy the projection may discard; the core expansion gets the rest.
  double projectionBudget = 0.3;
  PowerOptions power;
  // Beyond the paper (refine.h): after the greedy pass, refine all terms jointly by ALS and keep the
  // fewest that still meet the rule. TPE only (an SVD truncation is already optimal).
  bool refine = false;
  // The power method's passes over the (projected) tensor in double instead of float (Tensor::single).
  // The search is self-correcting (each iteration starts from the last one's vectors, and a rounding
  // error in a contraction moves alpha only to second order), and every error norm and the stopping
  // rule stay in double on the full data, so a float search meets the same rule with the same terms
  // (Table 2 data: 49.98 against 49.97 per tensor) at 1.2 times the speed; double is for comparison.
  bool doubleSearch = false;
  // Where a TPE tensor stops at rule.maxTerms without meeting the rule, also try the other methods
  // (svd, tpe3, tpe4) and keep whichever meets it in the fewest bytes (polygon_compressor.h). The
  // model records each tensor's method, so the engine decodes it either way.
  bool switchAtTermCap = true;
  // The model's factor blocks will be zstd-coded (`btfx compress --zstd`): the choices between methods
  // (`--method best`, the term-cap switch) compare the coded bytes.
  bool entropyCoded = false;
};

// Phases of compressPacked, timed on the thread's CPU clock (the speed profile of `btfx bench compress`).
enum Phase : size_t { PhasePrepare, PhaseProject, PhaseExpand, PhaseQuantize, PhaseVerify, kPhaseCount };
constexpr const char* kPhaseNames[kPhaseCount] = {"prepare", "project", "expand", "lift+quantise", "verify"};

struct ChannelStats {
  double phaseSeconds[kPhaseCount] = {};
  double dataSquared = 0;     // ||A||^2 of the packed data, DC included
  double targetSquared = 0;   // the stopping rule's bound on ||R||^2
  double residualSquared = 0; // ||A - decode(stored)||^2, from the residual after quantisation
  size_t powerIterations = 0, nonConverged = 0, restarts = 0;
  size_t verifyRounds = 0;   // quantise-and-check rounds (1 unless quantisation cost a term)
  std::vector<size_t> coreDims; // projected core sizes (empty when unprojected)
  double truncationSquared = 0; // energy the projection discarded
  bool metTarget = false;       // false only when maxTerms stopped the expansion first
};

struct ChannelResult {
  Method method = Method::Tpe3;
  std::vector<size_t> dims; // packed mode sizes
  QuantizedDc dc;           // empty q when DC is not separated
  QuantizedExpansion terms; // rank-1 terms (svd, tpe3, tpe4); for tucker empty with the packed dims
  QuantizedTucker tucker;   // tucker only
  ChannelStats stats;
};

// Failure(Input) naming `where` and the sample if a value is NaN or infinite.
void checkFiniteSamples(std::span<const float> values, const char* where);

// Compresses texture-major samples (values[texture * texels + texel]) of one channel.
// Throws Failure(Input) naming `where` if a value is NaN or infinite.
// `present` (one flag per texture, may be empty = all present) matters only with MissingMode::Weighted;
// then the rule counts, and stats report, the present textures only.
ChannelResult compressChannel(const Grid& grid, std::span<const float> values, const ChannelOptions& options,
                              const char* where = "", std::span<const uint8_t> present = {});

// The same for an already packed, finite tensor whose mode 0 is the texel and whose other modes flatten
// to `textures` stopping-rule units (a texture, or a texture and colour): the colour-as-a-mode packing
// uses it. options.method picks SVD (order 2) or TPE (any order).
ChannelResult compressPacked(Tensor a, size_t textures, const ChannelOptions& options);
// The same with the rule's bound on ||R||^2 given directly.
ChannelResult compressPackedTo(Tensor a, double targetSquared, const ChannelOptions& options);

// Decodes a channel back into texture-major samples (for checks and tools).
std::vector<double> decodeChannel(const Grid& grid, const ChannelResult& r);

} // namespace btfx::compress
