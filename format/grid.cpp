#include "format/grid.h"

namespace btfx::format {

std::string_view methodName(Method m) {
  switch (m) {
  case Method::Svd: return "svd";
  case Method::Tpe3: return "tpe3";
  case Method::Tpe4: return "tpe4";
  case Method::Tucker: return "tucker";
  }
  return "?";
}

bool parseMethod(std::string_view name, Method& out) {
  for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4, Method::Tucker})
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
  }
  return {};
}

} // namespace btfx::format
