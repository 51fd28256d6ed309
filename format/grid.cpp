#include "format/grid.h"

#include <cmath>

namespace btfx::format {

std::string_view methodName(Method m) {
  switch (m) {
  case Method::Svd: return "svd";
  case Method::Tpe3: return "tpe3";
  case Method::Tpe4: return "tpe4";
  case Method::Tucker: return "tucker";
  case Method::Colour: return "colour";
  }
  return "?";
}

bool parseMethod(std::string_view name, Method& out) {
  for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4, Method::Tucker, Method::Colour})
    if (name == methodName(m)) {
      out = m;
      return true;
    }
  return false;
}

std::vector<size_t> packedDims(Method m, const Grid& g) {
  switch (m) {
  case Method::Svd: return {g.texels, g.textures()};
  case Method::Tpe3: return {g.texels, g.views(), g.lights()};
  case Method::Tpe4: return {g.texels, g.views(), g.lightTheta, g.lightPhi};
  case Method::Tucker: return {g.texels, g.views(), g.lights()};
  case Method::Colour: return {g.texels, g.views(), g.lights(), kColourModeChannels};
  }
  return {};
}

std::string samplingProblem(const Grid& grid, const float stepDegrees[4]) {
  const size_t counts[4] = {grid.viewTheta, grid.viewPhi, grid.lightTheta, grid.lightPhi};
  const char* names[4] = {"view azimuth", "view elevation", "light azimuth", "light elevation"};
  for (int k = 0; k < 4; ++k) {
    const double step = stepDegrees[k];
    if (!std::isfinite(step) || step <= 0) return std::string(names[k]) + " interval not positive";
    const bool azimuth = k % 2 == 0;
    const double span = azimuth ? double(counts[k]) * step : double(counts[k] - 1) * step;
    if (span > (azimuth ? 360.0 : 180.0) + 1e-3)
      return std::string(names[k]) + " interval " + std::to_string(step) + " x " + std::to_string(counts[k]) +
             " steps spans " + std::to_string(span) + " degrees; at most " + (azimuth ? "360 (a turn)" : "180 (pole to pole)");
  }
  return {};
}

} // namespace btfx::format
