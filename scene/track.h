#pragma once
// A scene value that may change over time (scenes/README.md, "Animation"): one value, or keys (time in
// seconds, value) interpolated linearly between keys and held before the first and after the last.
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace btfx::scene {

template <typename T>
struct Track {
  std::vector<std::pair<double, T>> keys; // times strictly increasing; one key: a constant

  Track() = default;
  Track(T constant) : keys{{0.0, constant}} {} // NOLINT(google-explicit-constructor)

  bool animated() const { return keys.size() > 1; }
  // The value at time t (seconds).
  T at(double t) const {
    if (keys.empty()) return T{};
    if (t <= keys.front().first) return keys.front().second;
    if (t >= keys.back().first) return keys.back().second;
    size_t i = 1;
    while (keys[i].first < t) ++i;
    const auto& [t0, v0] = keys[i - 1];
    const auto& [t1, v1] = keys[i];
    const double w = (t - t0) / (t1 - t0);
    return v0 * (1.0 - w) + v1 * w;
  }
  // The time of the last key (0 for a constant).
  double end() const { return keys.empty() ? 0.0 : keys.back().first; }
};

} // namespace btfx::scene
