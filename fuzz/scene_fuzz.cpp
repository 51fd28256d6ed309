// Scene files (engine/render/scene.h): the input as scene.json, read with every field checked.
#include "engine/render/scene.h"
#include "base/error.h"
#include "fuzz/fuzz_target.h"

BTFX_FUZZ_TARGET(scene)(const uint8_t* data, size_t size) {
  try {
    const std::filesystem::path path = btfx::fuzz::writeScratch("scene.json", std::span(data, size));
    (void)btfx::engine::readScene(path);
  } catch (const btfx::Failure&) {
  }
  return 0;
}
