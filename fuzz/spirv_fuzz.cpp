// SPIR-V reflection (engine/vk/shader.h): the input as little-endian words (a trailing partial word is
// dropped), reflected as a shader module.
#include <cstring>
#include <vector>

#include "engine/vk/shader.h"
#include "base/error.h"
#include "fuzz/fuzz_target.h"

BTFX_FUZZ_TARGET(spirv)(const uint8_t* data, size_t size) {
  std::vector<uint32_t> words(size / 4);
  if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
  try {
    (void)btfx::engine::reflectSpirv(words, "fuzz.spv");
  } catch (const btfx::Failure&) {
  }
  return 0;
}
