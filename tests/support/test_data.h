#pragma once
// Small synthetic databases and models for the compress and format tests (ASan-friendly sizes).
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

} // namespace btfx::test
