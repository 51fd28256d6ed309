#pragma once
// Small synthetic databases and models for the compress and format tests (ASan-friendly sizes).
#include <cmath>
#include <filesystem>

#include "format/btf_database.h"
#include "bench/synthetic_btf.h"

namespace btfx::test {

// A reduced grid: 28 texels (triangle side 7), 6 x 2 views, 6 x 3 lights = 216 textures.
inline bench::SyntheticBtfOptions smallBtf() {
  bench::SyntheticBtfOptions o;
  o.grid = {28, 6, 2, 6, 3};
  return o;
}

inline format::Mesh fanMesh(size_t triangles) {
  format::Mesh m;
  m.positions = {0, 0, 0};
  for (size_t v = 0; v <= triangles; ++v) {
    m.positions.push_back(float(v));
    m.positions.push_back(1.0f);
    m.positions.push_back(0.0f);
  }
  for (size_t t = 0; t < triangles; ++t) {
    m.indices.push_back(0);
    m.indices.push_back(uint32_t(t + 1));
    m.indices.push_back(uint32_t(t + 2));
  }
  return m;
}

inline std::filesystem::path freshDir(const char* name) {
  std::filesystem::path dir = std::filesystem::path(BTFX_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// One polygon on smallBtf's grid whose texture means vary smoothly with view and light, as a turntable
// capture's do (a few singular terms hold them), with a texture pattern that a few terms hold too.
inline format::PolygonTextures smoothDcPolygon() {
  format::PolygonTextures p;
  p.grid = smallBtf().grid;
  const size_t texels = p.grid.texels, views = p.grid.views(), lights = p.grid.lights();
  p.values.resize(p.channels * p.grid.textures() * texels);
  p.present.assign(p.grid.textures(), 1);
  for (size_t c = 0; c < p.channels; ++c)
    for (size_t v = 0; v < views; ++v)
      for (size_t l = 0; l < lights; ++l) {
        const double dc = 110 + 20 * double(c) + 40 * std::cos(0.3 * double(v)) * std::sin(0.2 * double(l) + 0.5) +
                          15 * std::cos(0.1 * double(l) * double(c + 1));
        for (size_t i = 0; i < texels; ++i)
          p.values[((c * views + v) * lights + l) * texels + i] =
              float(dc + 25 * std::sin(0.4 * double(i)) * std::cos(0.3 * double(l)) + 10 * std::cos(0.7 * double(i) + 0.2 * double(v)));
      }
  return p;
}

} // namespace btfx::test
