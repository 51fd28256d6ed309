// Scene files (scene/scene.h), versions 1 and 2: the input as scene.json, read with every field checked.
#include "scene/scene.h"
#include "base/error.h"
#include "fuzz/fuzz_target.h"

BTFX_FUZZ_TARGET(scene)(const uint8_t* data, size_t size) {
  try {
    const std::filesystem::path path = btfx::fuzz::writeScratch("scene.json", std::span(data, size));
    (void)btfx::scene::readScene(path);
  } catch (const btfx::Failure&) {
  }
  return 0;
}
