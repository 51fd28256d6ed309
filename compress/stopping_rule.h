#pragma once
// When an expansion has enough terms. The paper (section 4) stops at (||R||/||A||)^2 < eps, and in its
// experiment at "a root of sum of squared error less than 15.0". btfx reads the latter per texture:
// a polygon's tensor of T textures is done when ||R||_F <= rssPerTexture * sqrt(T), i.e. the
// root-mean-square over textures of each texture's RSS is at most 15 (FORMATS.md explains why).
#include <cstddef>
#include <optional>

namespace btfx::compress {

struct StoppingRule {
  std::optional<double> eps;           // tolerable squared error rate ||R||^2 / ||A||^2
  std::optional<double> rssPerTexture; // root of sum of squared error per texture (paper: 15.0)
  size_t maxTerms = 256;               // hard cap on terms per tensor

  // The residual energy ||R||_F^2 at which expansion stops, for a tensor of `textures` textures whose
  // squared norm, DC included, is `dataSquaredNorm`. The smaller bound wins when both are set; with
  // neither set the target is 0 and only maxTerms stops.
  double targetSquared(double dataSquaredNorm, size_t textures) const;
};

// The paper's experiment: RSS 15 per texture, at most 256 terms.
StoppingRule paperStoppingRule();

} // namespace btfx::compress
