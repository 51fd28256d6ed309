#pragma once
// Sizes at equal image error: how many times smaller than a reference method (svd) a method's model is at
// the reference's own rendered PSNR, read off the report's threshold sweep. The stopping rule bounds the
// tensor residual, not the image error, so methods at one threshold render up to a dB apart; compactness
// is compared at equal PSNR instead (issue 20's targets).
#include <optional>
#include <string>
#include <vector>

#include "bench/report.h"

namespace btfx::bench {

struct EqualPsnrRatio {
  double ratio = 0;    // reference bytes over the method's bytes at the reference's PSNR
  bool atLeast = false; // the method's loosest sweep point already renders above that PSNR: a lower bound
};

// The method's sweep rows (`sweep`) give bytes per polygon against PSNR vs the raw database; its
// bytes at the reference's PSNR at `threshold` are interpolated log-linearly between the two points that
// bracket it. nullopt where a row is missing or the method's tightest point renders below that PSNR.
std::optional<EqualPsnrRatio> smallerAtEqualPsnr(const std::vector<ReportCompression>& rows, const std::string& method,
                                                 const std::string& reference, double threshold);

} // namespace btfx::bench
