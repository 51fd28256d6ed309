#include "compress/stopping_rule.h"

#include <algorithm>
#include <limits>

namespace btfx::compress {

double StoppingRule::targetSquared(double dataSquaredNorm, size_t textures) const {
  double target = std::numeric_limits<double>::infinity();
  if (eps) target = std::min(target, *eps * dataSquaredNorm);
  if (rssPerTexture) target = std::min(target, *rssPerTexture * *rssPerTexture * double(textures));
  return target == std::numeric_limits<double>::infinity() ? 0.0 : target;
}

StoppingRule paperStoppingRule() {
  StoppingRule rule;
  rule.rssPerTexture = 15.0;
  return rule;
}

} // namespace btfx::compress
