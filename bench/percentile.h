#pragma once
// The p-quantile of a benchmark's samples by nearest rank (p = 0.5: the median; for an odd count the middle
// one); 0 for no samples. One definition for every benchmark's medians and tails.
#include <vector>

namespace btfx::bench {

double percentile(std::vector<double> v, double p);

} // namespace btfx::bench
