// The compressed model reader (format/model_file.h, through decodeModel) on arbitrary bytes, from memory:
// once as given, then with its checksums recomputed (format::resealModel: the whole file's, or a version 5
// file's index and polygon checksums), so that mutations reach the sections behind them.
#include <cstring>
#include <span>
#include <vector>

#include "format/model_file.h"
#include "format/model_format.h"
#include "fuzz/fuzz_target.h"

namespace {

void decode(std::span<const uint8_t> bytes) {
  try {
    (void)btfx::format::decodeModel(std::as_bytes(bytes), "fuzz.btfm");
  } catch (const btfx::Failure&) {
  }
}

} // namespace

BTFX_FUZZ_TARGET(model)(const uint8_t* data, size_t size) {
  decode(std::span(data, size));
  if (size < 4) return 0;
  std::vector<uint8_t> fixed(data, data + size);
  btfx::format::resealModel(std::as_writable_bytes(std::span(fixed)));
  if (std::memcmp(fixed.data(), data, size) == 0) return 0;
  decode(fixed);
  return 0;
}
