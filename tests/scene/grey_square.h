#pragma once
// A captured object for scene tests whose every change of picture is the scene's: a flat square whose
// textures are one grey under every condition.
#include "compress/polygon_compressor.h"
#include "format/model_format.h"

namespace btfx::test {

// A 1 x 1 square in y = 0 facing +y, its textures all `code` (4 x 2 views, 4 x 3 lights, 6 texels).
inline format::Model greySquare(float code = 200.0f) {
  format::PolygonTextures p;
  p.grid = {6, 4, 2, 4, 3};
  p.channels = 3;
  p.values.assign(3 * p.grid.textures() * p.grid.texels, code);
  p.present.assign(p.grid.textures(), 1);
  format::Model m;
  m.grid = p.grid;
  m.channels = 3;
  m.stepDegrees[0] = 90, m.stepDegrees[1] = 30, m.stepDegrees[2] = 90, m.stepDegrees[3] = 30;
  m.viewElevationStartDeg = 0;
  m.lightElevationStartDeg = -30;
  m.mesh.positions = {-0.5f, 0, -0.5f, -0.5f, 0, 0.5f, 0.5f, 0, 0.5f, 0.5f, 0, -0.5f};
  m.mesh.indices = {0, 1, 2, 0, 2, 3}; // counter-clockwise seen from +y
  const compress::ChannelOptions options = compress::paperChannelOptions(format::Method::Tpe3);
  for (int polygon = 0; polygon < 2; ++polygon)
    for (format::ModelChannel& c : compress::compressPolygon(p, options, "square")) m.tensors.push_back(std::move(c));
  return m;
}

} // namespace btfx::test
