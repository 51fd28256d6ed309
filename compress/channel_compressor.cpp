#include "compress/channel_compressor.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <string>

#include "base/cpu_time.h"
#include "compress/factored_dc.h"
#include "compress/missing.h"
#include "compress/refine.h"
#include "compress/subspace.h"
#include "compress/svd_baseline.h"

namespace btfx::compress {
namespace {

// Residual energy below this fraction of the data's is round-off (DC separation of a constant set).
constexpr double kRoundoffEnergy = 1e-24;
// Quantise-and-check rounds before giving up on meeting the rule (each adds terms).
constexpr size_t kMaxVerifyRounds = 6;

// The power method on the full tensor or on its projected core, continuing `core` (expansion in the
// space it was found in) down to `target`; returns the expansion in the full space.
// Adds the CPU time since the last mark to a phase.
class PhaseClock {
public:
  explicit PhaseClock(ChannelStats& s) : stats_(s), last_(threadCpuSeconds()) {}
  void mark(Phase p) {
    const double now = threadCpuSeconds();
    stats_.phaseSeconds[p] += now - last_;
    last_ = now;
  }

private:
  ChannelStats& stats_;
  double last_;
};

Expansion expandTpe(const Tensor& ac, const SubspaceProjection* p, double target, size_t maxTerms,
                    const ChannelOptions& options, bool refine, Expansion& core, ChannelStats& stats,
                    PhaseClock& clock) {
  PowerStats ps;
  const Tensor& space = p ? p->core : ac;
  const double spaceTarget = p ? std::max(target - p->truncationSquared, 0.0) : target;
  expandPowerMethod(space, spaceTarget, maxTerms, options.power, core, ps);
  if (refine) refineToFewestTerms(space, core, spaceTarget);
  stats.powerIterations += ps.iterations;
  stats.nonConverged += ps.nonConverged;
  stats.restarts += ps.restarts;
  clock.mark(PhaseExpand);
  return p ? liftExpansion(*p, core) : core;
}

} // namespace

void checkFiniteSamples(std::span<const float> values, const char* where) {
  // A float is NaN or infinite exactly when its exponent bits are all set: one branch-free pass (an
  // integer reduction the compiler vectorises), then a search for the first culprit only if there is one.
  uint32_t nonFinite = 0;
  for (const float v : values) nonFinite |= uint32_t((std::bit_cast<uint32_t>(v) & 0x7f800000u) == 0x7f800000u);
  if (!nonFinite) return;
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Failure(inputError(where, "sample " + std::to_string(i),
                               std::isnan(values[i]) ? "is NaN" : "is infinite"));
}

ChannelResult compressChannel(const Grid& grid, std::span<const float> values, const ChannelOptions& options,
                              const char* where, std::span<const uint8_t> present) {
  checkFiniteSamples(values, where);
  if (options.method == Method::Colour)
    throw Failure(runtimeError("compressChannel: colour as a mode packs three channels (compressColourPolygon)"));
  if (options.missing == MissingMode::Weighted && !present.empty() &&
      std::find(present.begin(), present.end(), uint8_t(0)) != present.end())
    return compressWeighted(grid, values, present, options);
  return compressPacked(pack(options.method, grid, values), grid.textures(), options);
}

ChannelResult compressPacked(Tensor ac, size_t textures, const ChannelOptions& options) {
  const double data = squaredNorm(ac.data);
  return compressPackedTo(std::move(ac), options.rule.targetSquared(data, textures), options);
}

ChannelResult compressPackedTo(Tensor ac, double targetSquared, const ChannelOptions& options) {
  ChannelResult r;
  r.method = options.method;
  r.dims = ac.dims;
  ChannelStats& stats = r.stats;
  PhaseClock clock(stats);
  stats.dataSquared = squaredNorm(ac.data);
  stats.targetSquared = std::max(targetSquared, kRoundoffEnergy * stats.dataSquared);
  const double target = stats.targetSquared;
  const size_t maxTerms = options.rule.maxTerms;

  if (options.separateDc) {
    const std::vector<double> means = textureMeans(ac);
    if (options.factorDc && ac.order() >= 3) // (texels, views, lights...): views are mode 1
      r.dc = factorDc(means, ac.dims[1], means.size() / ac.dims[1], ac.dims[0], options.dcShare * target);
    else
      r.dc = quantizeDc(means);
    subtractDc(ac, dequantizeDc(r.dc)); // the DC's rounding stays in the AC part, which is checked
  }

  clock.mark(PhasePrepare);
  SubspaceProjection projection;
  const bool project = options.project && options.method != Method::Svd && options.method != Method::Tucker;
  if (project) {
    projection = projectLeadingSubspaces(ac, options.projectionBudget * target);
    stats.coreDims = projection.core.dims;
    stats.truncationSquared = projection.truncationSquared;
    if (!options.doubleSearch) projection.core.makeSingle();
  } else if (!options.doubleSearch && options.method != Method::Svd && options.method != Method::Tucker) {
    ac.makeSingle();
  }

  clock.mark(PhaseProject);
  if (options.method == Method::Tucker) {
    TuckerStats ts;
    r.tucker = compressTucker(ac, target, ts);
    r.terms.dims = ac.dims;
    r.terms.q.resize(ac.order());
    r.terms.scales.resize(ac.order());
    stats.residualSquared = ts.residualSquared;
    stats.truncationSquared = ts.truncationSquared;
    stats.verifyRounds = ts.rounds;
    stats.coreDims = r.tucker.ranks;
    stats.metTarget = stats.residualSquared <= target;
    clock.mark(PhaseExpand);
    return r;
  }
  Expansion core(project ? projection.core.dims : ac.dims);
  double tpeTarget = target;
  for (size_t round = 0; round < kMaxVerifyRounds; ++round) {
    ++stats.verifyRounds;
    Expansion full;
    if (options.method == Method::Svd) {
      full = truncatedSvd(ac, target, maxTerms, round).expansion;
      clock.mark(PhaseExpand);
    } else {
      full = expandTpe(ac, project ? &projection : nullptr, tpeTarget, maxTerms, options, options.refine && round == 0,
                       core, stats, clock);
    }
    r.terms = quantize(full);
    const Expansion stored = dequantize(r.terms);
    clock.mark(PhaseQuantize);
    stats.residualSquared = residualSquared(ac, stored, r.terms.terms());
    clock.mark(PhaseVerify);
    stats.metTarget = stats.residualSquared <= target;
    if (stats.metTarget && options.fewerBits) {
      for (uint32_t bits : format::kCodeBits) {
        if (bits >= 16) break;
        QuantizedExpansion fewer = quantize(full, bits);
        const double residual = residualSquared(ac, dequantize(fewer), fewer.terms());
        if (residual <= target) {
          r.terms = std::move(fewer);
          stats.residualSquared = residual;
          break;
        }
      }
      clock.mark(PhaseVerify);
    }
    if (stats.metTarget || r.terms.terms() >= maxTerms) break;
    // Quantisation (or the projection's estimate) left the rule unmet by a hair: aim lower and go on.
    tpeTarget -= (stats.residualSquared - target) + 0.01 * target;
  }
  return r;
}

std::vector<double> decodeChannel(const Grid& grid, const ChannelResult& r) {
  Tensor t(r.dims);
  if (r.method == Method::Tucker) t = decodeTucker(r.tucker);
  else accumulate(dequantize(r.terms), r.terms.terms(), 1.0, t);
  const size_t textures = grid.textures();
  std::vector<double> dc = r.dc.q.empty() ? std::vector<double>(textures, 0.0) : dequantizeDc(r.dc);
  std::vector<double> out(textures * grid.texels);
  for (size_t tex = 0; tex < textures; ++tex)
    for (size_t i = 0; i < grid.texels; ++i) out[tex * grid.texels + i] = t.data[i * textures + tex] + dc[tex];
  return out;
}

} // namespace btfx::compress
